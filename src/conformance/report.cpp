#include "conformance/report.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "io/atomic_file.h"
#include "io/image_compare.h"
#include "io/image_io.h"

namespace refsplat::conformance {
namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string base64(const std::vector<uint8_t>& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  for (size_t i = 0; i < in.size(); i += 3) {
    const uint32_t b = uint32_t(in[i]) << 16 | (i + 1 < in.size() ? uint32_t(in[i + 1]) << 8 : 0) |
                       (i + 2 < in.size() ? uint32_t(in[i + 2]) : 0);
    out += k[b >> 18 & 63];
    out += k[b >> 12 & 63];
    out += i + 1 < in.size() ? k[b >> 6 & 63] : '=';
    out += i + 2 < in.size() ? k[b & 63] : '=';
  }
  return out;
}

// A float image as 8-bit RGBA (GL's conversion: round to nearest).
std::vector<uint8_t> to_rgba8(const ImageF& img) {
  std::vector<uint8_t> out(img.rgba.size());
  for (size_t i = 0; i < img.rgba.size(); ++i) {
    const float v = std::clamp(img.rgba[i], 0.0f, 1.0f);
    out[i] = uint8_t(std::floor(v * 255.0f + 0.5f));
  }
  return out;
}

// Shown opaque: the alpha a framebuffer holds is not a coverage to see through.
std::string img_tag(const std::vector<uint8_t>& rgba, int w, int h, const std::string& alt) {
  return fmt::format("<img alt=\"{}\" width=\"{}\" height=\"{}\" src=\"data:image/png;base64,{}\">", escape(alt),
                     std::min(2 * w, 384), std::min(2 * w, 384) * h / w, base64(encode_png_rgba8(rgba, w, h, false)));
}

std::string limits_text(const ToleranceClass& t) {
  std::string s;
  for (const Limit& l : t.limits)
    s += fmt::format("{}at most {:g}% of pixels off by more than {} step{} (warn above {:g}%)", s.empty() ? "" : "; ",
                     l.fail_percent, l.over_lsb, l.over_lsb == 1 ? "" : "s", l.warn_percent);
  return s.empty() ? "no limits" : s;
}

std::string summary_line(const SuiteResult& r) {
  return fmt::format("{} cases: {} failed, {} warned, {} passed", r.cases.size(), r.failed, r.warned, r.passed);
}

const char* kStyle = R"(
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5em; color: #222; }
h1 { font-size: 1.4em; margin: 0 0 .3em; }
.summary { margin-bottom: 1em; }
.case { border: 1px solid #ccc; border-radius: 6px; margin: 0 0 1em; padding: .6em .9em; }
.case h2 { font-size: 1.05em; margin: 0 0 .3em; }
.badge { display: inline-block; min-width: 3.2em; text-align: center; color: #fff; border-radius: 4px;
         padding: 0 .4em; margin-right: .5em; font-weight: bold; }
.fail .badge { background: #c00000; } .warn .badge { background: #c07000; } .pass .badge { background: #208020; }
.images { display: flex; gap: 1em; flex-wrap: wrap; margin: .5em 0; }
.images figure { margin: 0; } .images figcaption { font-size: .85em; color: #555; }
.images img { image-rendering: pixelated; border: 1px solid #999; background: #000; }
table.stats td { padding: 0 1em 0 0; } .notes { color: #900; } .muted { color: #666; font-size: .9em; }
)";

const char* kScript = R"(
document.getElementById('only-problems').addEventListener('change', function (e) {
  document.querySelectorAll('.case.pass').forEach(function (c) { c.hidden = e.target.checked; });
});
)";

}  // namespace

std::vector<size_t> report_order(const SuiteResult& r) {
  std::vector<size_t> order(r.cases.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto rank = [&](size_t i) { return r.cases[i].verdict == Verdict::Fail ? 0 : r.cases[i].verdict == Verdict::Warn ? 1 : 2; };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return rank(a) < rank(b); });
  return order;
}

void write_report_html(const SuiteResult& r, const std::string& renderer, const std::string& path) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>refsplat conformance: " +
                  escape(renderer) + "</title>\n<style>" + kStyle + "</style></head><body>\n";
  h += "<h1>refsplat conformance: " + escape(renderer) + "</h1>\n";
  h += fmt::format("<div class=\"summary\"><b>{}</b>. Suite version {}, set {}, exported by refsplat {}. "
                   "<label><input type=\"checkbox\" id=\"only-problems\"> show failures and warnings only</label></div>\n",
                   escape(summary_line(r)), r.manifest.version, escape(r.manifest.set), escape(r.manifest.refsplat_version));
  for (size_t i : report_order(r)) {
    const CaseResult& c = r.cases[i];
    const CaseEntry& e = *c.entry;
    const ToleranceClass& t = r.manifest.tolerance(e);
    h += fmt::format("<section class=\"case {}\" id=\"{}\">\n<h2><span class=\"badge\">{}</span>{}</h2>\n", to_string(c.verdict),
                     escape(e.id), to_string(c.verdict), escape(e.id));
    h += "<div>" + escape(e.feature) + "</div>\n";
    h += "<div class=\"muted\">GL state: " + escape(fmt::format("{}", fmt::join(e.gl_state, "; "))) + "</div>\n";
    h += "<div class=\"muted\">Tolerance " + escape(t.name) + ": " + escape(limits_text(t)) + ". " + escape(t.reason) +
         "</div>\n";
    if (!c.problem.empty()) h += "<p class=\"notes\">" + escape(c.problem) + "</p>\n";
    if (c.problem.empty()) {
      h += fmt::format(
          "<table class=\"stats\"><tr><td>largest error {} steps at pixel ({}, {}) channel {}</td><td>{:.3g}% of pixels "
          "over 1 step, {:.3g}% over 3</td><td>mean {:.3g}, RMS {:.3g}, PSNR {:.2f} dB</td><td>against the {}</td></tr></table>\n",
          c.max_lsb, c.stats.max_x, c.stats.max_y, "RGBA"[c.stats.max_channel], c.over1_percent, c.over3_percent,
          c.stats.mean_error, c.stats.rms_error, c.stats.psnr, c.float_reference ? "float EXR" : "8-bit PNG");
      for (const std::string& n : c.limit_notes) h += "<div class=\"notes\">" + escape(n) + "</div>\n";
      if (!c.worst_primitives.empty())
        h += "<div class=\"muted\">Primitives at the worst pixel: " +
             escape(fmt::format("{}", fmt::join(c.worst_primitives, "; "))) + "</div>\n";
    }
    h += "<div class=\"images\">";
    if (!c.reference.rgba.empty())
      h += "<figure>" + img_tag(to_rgba8(c.reference), e.width, e.height, e.id + " reference") +
           "<figcaption>reference</figcaption></figure>";
    if (!c.image.rgba.empty())
      h += "<figure>" + img_tag(to_rgba8(c.image), c.image.width, c.image.height, e.id + " candidate") +
           "<figcaption>candidate</figcaption></figure>";
    if (c.problem.empty())
      h += "<figure>" +
           img_tag(heat_map_rgba8(c.reference, c.image, std::max(c.stats.max_error, 1e-6)), e.width, e.height,
                   e.id + " difference") +
           fmt::format("<figcaption>difference (brightest: {} step{})</figcaption></figure>", c.max_lsb, c.max_lsb == 1 ? "" : "s");
    h += "</div>\n</section>\n";
  }
  h += std::string("<script>") + kScript + "</script>\n</body></html>\n";
  write_bytes_atomically(path, {reinterpret_cast<const uint8_t*>(h.data()), h.size()});
}

void write_results_json(const SuiteResult& r, const std::string& renderer, const std::string& path) {
  nlohmann::ordered_json j;
  j["renderer"] = renderer;
  j["refsplat_suite"] = r.manifest.version;
  j["summary"] = {{"cases", r.cases.size()}, {"passed", r.passed}, {"warned", r.warned}, {"failed", r.failed}};
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (const CaseResult& c : r.cases) {
    nlohmann::ordered_json k{{"id", c.entry->id}, {"tolerance", c.entry->tolerance}, {"verdict", to_string(c.verdict)}};
    if (!c.problem.empty()) k["problem"] = c.problem;
    else
      k.update({{"max_lsb", c.max_lsb}, {"over1_percent", c.over1_percent}, {"over3_percent", c.over3_percent},
                {"psnr", std::isfinite(c.stats.psnr) ? nlohmann::ordered_json(c.stats.psnr) : nlohmann::ordered_json("inf")},
                {"notes", c.limit_notes}});
    cases.push_back(std::move(k));
  }
  j["cases"] = std::move(cases);
  const std::string text = j.dump(2) + "\n";
  write_bytes_atomically(path, {reinterpret_cast<const uint8_t*>(text.data()), text.size()});
}

void write_junit_xml(const SuiteResult& r, const std::string& renderer, const std::string& path) {
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += fmt::format("<testsuites name=\"refsplat conformance\" tests=\"{}\" failures=\"{}\">\n", r.cases.size(), r.failed);
  x += fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"0\" skipped=\"0\">\n", escape(renderer),
                   r.cases.size(), r.failed);
  for (const CaseResult& c : r.cases) {
    const CaseEntry& e = *c.entry;
    x += fmt::format("    <testcase classname=\"refsplat.{}\" name=\"{}\"", escape(e.set), escape(e.id));
    std::string detail = c.problem;
    for (const std::string& n : c.limit_notes) detail += (detail.empty() ? "" : "; ") + n;
    if (c.verdict == Verdict::Pass) {
      x += "/>\n";
      continue;
    }
    x += ">\n";
    if (c.verdict == Verdict::Fail)
      x += "      <failure message=\"" + escape(detail) + "\" type=\"tolerance\">" + escape(e.feature) + "</failure>\n";
    else
      x += "      <system-out>warning: " + escape(detail) + "</system-out>\n";
    x += "    </testcase>\n";
  }
  x += "  </testsuite>\n</testsuites>\n";
  write_bytes_atomically(path, {reinterpret_cast<const uint8_t*>(x.data()), x.size()});
}

}  // namespace refsplat::conformance
