#include "framework/figures.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "framework/error.hpp"
#include "framework/format.hpp"

namespace flotilla {

namespace fs = std::filesystem;

namespace {

void allow(const Json& obj, const std::string& at, const std::set<std::string>& keys,
           const char* what) {
  if (!obj.is_object()) throw DiagramError(at + ": expected " + std::string(what));
  for (const auto& [k, v] : obj.items())
    if (!keys.count(k)) {
      std::string list;
      for (const auto& key : keys) list += (list.empty() ? "" : ", ") + key;
      throw DiagramError(at + "/" + k + ": unknown key '" + k + "' (allowed: " + list + ")");
    }
}

void require_string(const Json& obj, const char* key, const std::string& at) {
  if (!obj.contains(key) || !obj[key].is_string())
    throw DiagramError(at + "/" + key + ": expected a string");
}

void check_range(const Json& obj, const char* key, const std::string& at) {
  if (!obj.contains(key)) return;
  const Json& r = obj[key];
  if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number() ||
      !(r[0].get<double>() < r[1].get<double>()))
    throw DiagramError(at + "/" + key + ": expected [low, high] with low < high");
}

// A gnuplot string literal.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

void validate_figures(const Json& figures, const std::string& where) {
  if (!figures.is_object()) throw DiagramError(where + ": expected an object {variant: [figures]}");
  for (const auto& [variant, list] : figures.items()) {
    const std::string at = where + "/" + variant;
    if (!list.is_array()) throw DiagramError(at + ": expected an array of figures");
    std::set<std::string> names;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string fat = at + "/" + std::to_string(i);
      const Json& fig = list[i];
      allow(fig, fat, {"name", "title", "size", "layout", "panels", "description"}, "a figure");
      require_string(fig, "name", fat);
      const std::string name = fig["name"].get<std::string>();
      if (name.empty() || name.find_first_not_of(
                              "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") !=
                              std::string::npos)
        throw DiagramError(fat + "/name: expected letters, digits, '_' or '-' (it names the file)");
      if (!names.insert(name).second)
        throw DiagramError(fat + "/name: duplicate figure '" + name + "'");
      for (const char* key : {"size", "layout"})
        if (fig.contains(key)) {
          const Json& v = fig[key];
          if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() ||
              !v[1].is_number_integer() || v[0].get<int>() < 1 || v[1].get<int>() < 1 ||
              v[0].get<int>() > 10000 || v[1].get<int>() > 10000)
            throw DiagramError(fat + "/" + key + ": expected two positive integers");
        }
      if (!fig.contains("panels") || !fig["panels"].is_array() || fig["panels"].empty())
        throw DiagramError(fat + "/panels: expected a non-empty array of panels");
      for (std::size_t p = 0; p < fig["panels"].size(); ++p) {
        const std::string pat = fat + "/panels/" + std::to_string(p);
        const Json& panel = fig["panels"][p];
        allow(
            panel, pat,
            {"title", "xlabel", "ylabel", "xrange", "yrange", "aspect", "key", "choice", "series"},
            "a panel");
        for (const char* key : {"title", "xlabel", "ylabel", "aspect", "key", "choice"})
          if (panel.contains(key) &&
              (!panel[key].is_string() ||
               panel[key].get<std::string>().find_first_of("\n\r") != std::string::npos))
            throw DiagramError(pat + "/" + key + ": expected a one-line string");
        check_range(panel, "xrange", pat);
        check_range(panel, "yrange", pat);
        if (!panel.contains("series") || !panel["series"].is_array() || panel["series"].empty())
          throw DiagramError(pat + "/series: expected a non-empty array of series");
        for (std::size_t s = 0; s < panel["series"].size(); ++s) {
          const std::string sat = pat + "/series/" + std::to_string(s);
          const Json& series = panel["series"][s];
          allow(series, sat, {"x", "y", "choice", "title", "offset", "style", "width"}, "a series");
          require_string(series, "x", sat);
          require_string(series, "y", sat);
          if (!series.contains("choice") && !panel.contains("choice"))
            throw DiagramError(sat + ": no \"choice\" (the run to plot) here or in its panel");
          for (const char* key : {"title", "choice"})
            if (series.contains(key) &&
                (!series[key].is_string() ||
                 series[key].get<std::string>().find_first_of("\n\r") != std::string::npos))
              throw DiagramError(sat + "/" + key + ": expected a one-line string");
          if (series.contains("width") && !series["width"].is_number())
            throw DiagramError(sat + "/width: expected a number");
          if (series.contains("offset") && !series["offset"].is_number())
            throw DiagramError(sat + "/offset: expected a number");
          if (series.contains("style")) {
            const Json& st = series["style"];
            if (!st.is_string() ||
                (st != "lines" && st != "dashed" && st != "dotted" && st != "points"))
              throw DiagramError(sat + "/style: expected lines, dashed, dotted or points");
          }
        }
      }
    }
  }
}

std::vector<std::string> draw_figures(const Json& figures, const std::string& directory,
                                      const std::map<std::string, std::string>& logs) {
  // Absolute, since gnuplot runs from inside it.
  const fs::path dir = fs::absolute(fs::path(directory) / "figures");
  fs::create_directories(dir);
  std::vector<std::string> written;
  for (const auto& fig : figures) {
    const std::string name = fig["name"].get<std::string>();
    const int width = fig.contains("size") ? fig["size"][0].get<int>() : 1000;
    const int height = fig.contains("size") ? fig["size"][1].get<int>() : 700;
    const int rows = fig.contains("layout") ? fig["layout"][0].get<int>() : 1;
    const int cols = fig.contains("layout") ? fig["layout"][1].get<int>() : 1;
    const fs::path png = dir / (name + ".png");
    std::ostringstream gp;
    gp << "# Written by flotilla compare; run `gnuplot " << name << ".gp` in this folder.\n"
       << "set terminal pngcairo size " << width << "," << height
       << " enhanced font 'Sans,10' linewidth 1.2\n"
       << "set output " << quoted(png.filename().string()) << "\n"
       << "set datafile separator ','\nset grid\nset key noenhanced\n";
    gp << "set multiplot layout " << rows << "," << cols;
    if (fig.contains("title"))
      gp << " title " << quoted(fig["title"].get<std::string>()) << " noenhanced";
    gp << "\n";
    for (const auto& panel : fig["panels"]) {
      gp << "reset session\nset datafile separator ','\nset grid\nset key noenhanced\n";
      gp << "set title " << quoted(panel.value("title", "")) << " noenhanced\n";
      gp << "set xlabel " << quoted(panel.value("xlabel", "")) << "\n";
      gp << "set ylabel " << quoted(panel.value("ylabel", "")) << "\n";
      for (const char* axis : {"xrange", "yrange"})
        if (panel.contains(axis))
          gp << "set " << axis << " [" << format_number(panel[axis][0].get<double>()) << ":"
             << format_number(panel[axis][1].get<double>()) << "]\n";
      if (panel.value("aspect", "") == "equal") gp << "set size ratio -1\n";
      if (!panel.contains("yrange")) gp << "set offsets 0, 0, graph 0.05, graph 0.05\n";
      const std::string key = panel.value("key", "");
      if (key == "off")
        gp << "unset key\n";
      else if (!key.empty())
        gp << "set key " << key << "\n";
      gp << "plot ";
      bool first = true;
      for (const auto& s : panel["series"]) {
        const std::string choice = s.contains("choice") ? s["choice"].get<std::string>()
                                                        : panel["choice"].get<std::string>();
        auto it = logs.find(choice);
        if (it == logs.end()) {
          std::string known;
          for (const auto& [c, f] : logs) known += (known.empty() ? "" : ", ") + c;
          throw Error("figure '" + name + "': series for choice '" + choice +
                      "', which this comparison did not run (it ran: " + known + ")");
        }
        const std::string rel = fs::relative(it->second, dir).string();
        const double offset = s.value("offset", 0.0);
        const std::string style = s.value("style", "lines");
        const double lw = s.value("width", 1.5);
        if (!first) gp << ", \\\n     ";
        first = false;
        gp << quoted(rel) << " using (column(" << quoted(s["x"].get<std::string>()) << ")):(column("
           << quoted(s["y"].get<std::string>()) << ")";
        if (offset != 0.0) gp << " - (" << format_number(offset) << ")";
        gp << ") with " << (style == "points" ? "points pt 7 ps 0.3" : "lines") << " lw "
           << format_number(lw);
        if (style == "dashed") gp << " dt 2";
        if (style == "dotted") gp << " dt 3";
        gp << " title " << quoted(s.value("title", choice + ": " + s["y"].get<std::string>()));
      }
      gp << "\n";
    }
    gp << "unset multiplot\n";
    const fs::path script = dir / (name + ".gp");
    {
      std::ofstream out(script);
      out << gp.str();
      if (!out) throw Error("cannot write '" + script.string() + "'");
    }
    const std::string log = (dir / (name + ".gnuplot.log")).string();
    const std::string cmd = "cd '" + dir.string() + "' && gnuplot '" + script.filename().string() +
                            "' > '" + log + "' 2>&1";
    if (std::system(cmd.c_str()) != 0 || !fs::exists(png))
      throw Error("gnuplot failed on '" + script.string() +
                  "' (is gnuplot installed? its output: " + log + ")");
    fs::remove(log);
    written.push_back(png.string());
  }
  return written;
}

}  // namespace flotilla
