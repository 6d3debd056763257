// The report's HTML: one document with the model (JSON) and every script and style inlined,
// so that it opens from disk with no network. A Content-Security-Policy forbids any request.
#include <string>

#include "framework/studies/report.hpp"
#include "framework/studies/report_assets.hpp"

namespace flotilla {
namespace {

// Text that may sit inside a <script> or <style> element: no "</" that could close it.
// A JSON document has '<' only inside strings, where "\u003c" means the same.
std::string inside_element(std::string_view text, bool is_json) {
  std::string out;
  out.reserve(text.size() + text.size() / 64);
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<' && (is_json || (i + 1 < text.size() && text[i + 1] == '/')))
      out += is_json ? "\\u003c" : "<\\";
    else
      out += text[i];
  }
  return out;
}

std::string escaped_html(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

std::string report_html(const Json& model) {
  const std::string title = "Flotilla report: " + model.value("folder", std::string());
  // Invalid UTF-8 in a file's text becomes U+FFFD rather than a failure.
  const std::string data = model.dump(-1, ' ', false, Json::error_handler_t::replace);
  std::string html;
  html.reserve(data.size() + 200000);
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html +=
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
      "script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data:\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>" + escaped_html(title) + "</title>\n";
  html += "<style>\n" + inside_element(report_assets::uplot_style(), false) + "\n</style>\n";
  html += "<style>\n" + inside_element(report_assets::page_style(), false) + "\n</style>\n";
  html += "</head>\n<body>\n<div id=\"report\"></div>\n";
  html += "<script type=\"application/json\" id=\"flotilla-model\">";
  html += inside_element(data, true);
  html += "</script>\n";
  html += "<script>\n" + inside_element(report_assets::uplot_script(), false) + "\n</script>\n";
  html += "<script>\n" + inside_element(report_assets::page_script(), false) + "\n</script>\n";
  html += "</body>\n</html>\n";
  return html;
}

}  // namespace flotilla
