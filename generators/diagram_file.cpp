#include "generators/diagram_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "framework/engine/error.hpp"

namespace flotilla::generators {

namespace fs = std::filesystem;

std::string relative_reference(const fs::path& target, const fs::path& directory) {
  const fs::path from = fs::absolute(directory.empty() ? fs::path(".") : directory);
  const fs::path relative = fs::relative(fs::absolute(target), from);
  return (relative.empty() ? fs::absolute(target) : relative).generic_string();
}

std::string format_diagram(const Json& diagram) {
  std::ostringstream out;
  out << "{";
  const char* separator = "\n";
  for (const auto& [key, value] : diagram.items()) {
    out << separator << "  " << Json(key).dump() << ": ";
    separator = ",\n";
    if (value.is_array() && !value.empty()) {
      out << "[";
      const char* item_separator = "\n";
      for (const Json& item : value) {
        out << item_separator << "    " << item.dump();
        item_separator = ",\n";
      }
      out << "\n  ]";
    } else if (value.is_object() && !value.empty()) {
      out << "{";
      const char* item_separator = "\n";
      for (const auto& [name, item] : value.items()) {
        out << item_separator << "    " << Json(name).dump() << ": " << item.dump();
        item_separator = ",\n";
      }
      out << "\n  }";
    } else {
      out << value.dump();
    }
  }
  out << "\n}\n";
  return out.str();
}

namespace {

// Writes `text` to `path` in place; throws Error naming `who` and `file` if it fails.
void write_text(const std::string& text, const fs::path& path, const fs::path& file,
                const std::string& who) {
  errno = 0;
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) {
    const int error = errno;
    throw Error(who + ": cannot write '" + file.string() + "'" +
                (error != 0 ? ": " + std::string(std::strerror(error)) : std::string()));
  }
}

}  // namespace

void write_diagram_text(const std::string& text, const fs::path& file, const std::string& who) {
  std::error_code ec;
  if (!file.parent_path().empty()) fs::create_directories(file.parent_path(), ec);
  // A device (--out /dev/stdout) is written in place: renaming over it would replace it.
  const fs::file_status status = fs::status(file, ec);
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    write_text(text, file, file, who);
    return;
  }
  // A file through FILE.partial, renamed when whole: a failure (a full disk) leaves any
  // previous FILE as it was.
  fs::path partial = file;
  partial += ".partial";
  try {
    write_text(text, partial, file, who);
  } catch (const Error&) {
    fs::remove(partial, ec);
    throw;
  }
  fs::rename(partial, file, ec);
  if (ec) {
    fs::remove(partial, ec);
    throw Error(who + ": cannot write '" + file.string() + "': " + ec.message());
  }
}

}  // namespace flotilla::generators
