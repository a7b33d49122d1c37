#include "t2r/bench/charts.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "t2r/bench/methods.hpp"
#include "t2r/domain/text.hpp"
#include "t2r/llm/replanning_prompt.hpp"

namespace t2r::bench {

namespace {

using domain::xml_escape;

constexpr double k_pad = 16, k_min_width = 660;
constexpr const char* k_dot = " \u00b7 ";

// An estimate of the rendered width of sans-serif text (code points times a mean advance).
double text_width(const std::string& s, double font) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return 0.6 * font * static_cast<double>(n);
}

std::vector<std::string> wrap(const std::string& text, double width, double font) {
  std::vector<std::string> lines;
  std::string line, word;
  auto flush_word = [&] {
    if (word.empty()) return;
    if (!line.empty() && text_width(line + " " + word, font) > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    word.clear();
  };
  for (char c : text) {
    if (c == ' ')
      flush_word();
    else
      word += c;
  }
  flush_word();
  if (!line.empty()) lines.push_back(line);
  return lines;
}

std::string hsl(double h, double s, double l) {
  h = std::fmod(h + 360.0, 360.0);
  const double c = (1 - std::abs(2 * l - 1)) * s, x = c * (1 - std::abs(std::fmod(h / 60.0, 2.0) - 1)), m = l - c / 2;
  double r = 0, g = 0, b = 0;
  if (h < 60)
    r = c, g = x;
  else if (h < 120)
    r = x, g = c;
  else if (h < 180)
    g = c, b = x;
  else if (h < 240)
    g = x, b = c;
  else if (h < 300)
    r = x, b = c;
  else
    r = c, b = x;
  auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  return fmt::format("#{:02x}{:02x}{:02x}", byte(r + m), byte(g + m), byte(b + m));
}

// The family a method's colour comes from: the Re-planning Prompt's variants, the planners without an LLM, or the
// name before its first '-' (ours-no-online and ours-err-offline share one).
std::string family_of(const std::string& method) {
  if (llm::parse_variant(method)) return "text2reaction";
  if (const MethodInfo* info = find_method(method); info && !info->uses_llm) return "baseline";
  return method.substr(0, method.find('-'));
}

std::string f2(double v) { return fmt::format("{:.2f}", v); }

// "51", or "48-51" when the counts differ.
std::string count_range(const std::vector<std::size_t>& ns) {
  if (ns.empty()) return "0";
  auto [lo, hi] = std::minmax_element(ns.begin(), ns.end());
  return *lo == *hi ? std::to_string(*lo) : fmt::format("{}\u2013{}", *lo, *hi);
}

std::string caption_text(const Metrics& m, const ChartOptions& o, const std::string& n_text) {
  std::string backend = o.backend_label.empty() || o.backend_label == "none"
                            ? std::string("no LLM backend (planners only)")
                            : "LLM backend: " + o.backend_label;
  std::string text =
      fmt::format("Suite {}{}{}{}{}", o.suite.empty() ? "(unnamed)" : o.suite, k_dot, backend, k_dot, n_text);
  std::size_t drawn = 0;
  for (const auto& mm : m.methods) drawn += mm.all.n;
  if (o.expected_episodes && drawn < o.expected_episodes)
    text += fmt::format("{}INCOMPLETE: {} of {} episodes", k_dot, drawn, o.expected_episodes);
  return text;
}

// The document around a chart's body: title and caption on top, the body below them.
std::string document(const std::string& id, double body_w, double body_h, const std::string& title,
                     const std::string& caption, const std::string& body) {
  const double width = std::ceil(std::max(body_w, k_min_width));
  auto lines = wrap(caption, width - 2 * k_pad, 12);
  const double header = 34 + 16.0 * static_cast<double>(lines.size()) + 6;
  const double height = std::ceil(header + body_h);
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"{}\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" "
      "font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"11\">\n",
      id, width, height, width, height);
  svg += fmt::format("<title>{}</title>\n<desc>{}</desc>\n", xml_escape(title), xml_escape(caption));
  svg += fmt::format(
      "<defs><pattern id=\"{}-hatch\" patternUnits=\"userSpaceOnUse\" width=\"6\" height=\"6\" "
      "patternTransform=\"rotate(45)\"><rect width=\"2.2\" height=\"6\" fill=\"#ffffff\" fill-opacity=\"0.7\"/>"
      "</pattern></defs>\n",
      id);
  svg += fmt::format("<rect class=\"background\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n", width, height);
  svg += fmt::format("<text class=\"chart-title\" x=\"{}\" y=\"24\" font-size=\"16\" font-weight=\"bold\">{}</text>\n",
                     k_pad, xml_escape(title));
  svg += "<text class=\"caption\" fill=\"#444\" font-size=\"12\">";
  for (std::size_t i = 0; i < lines.size(); ++i)
    svg += fmt::format("<tspan x=\"{}\" y=\"{}\">{}</tspan>", k_pad, 44 + 16 * i, xml_escape(lines[i]));
  svg += "</text>\n";
  svg += fmt::format("<g class=\"body\" transform=\"translate(0,{})\">\n{}</g>\n</svg>\n", header, body);
  return svg;
}

std::string swatch(const std::string& id, double x, double y, double w, double h, const MethodStyle& s,
                   const std::string& cls) {
  std::string out = fmt::format(
      "<rect class=\"{}\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\" stroke=\"{}\" "
      "stroke-width=\"0.8\"/>",
      cls, x, y, w, h, s.fill, s.stroke);
  if (s.hatched)
    out += fmt::format(
        "<rect class=\"hatch\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"url(#{}-hatch)\"/>",
        x, y, w, h, id);
  return out + "\n";
}

// A legend of methods as one column, with a little space between families.
std::string legend(const std::string& id, double x, double y, const std::vector<std::string>& names,
                   const std::vector<MethodStyle>& styles, double& height) {
  std::string out =
      fmt::format("<g class=\"legend\">\n<text x=\"{}\" y=\"{}\" font-weight=\"bold\">Method</text>\n", x, y + 10);
  double row = y + 18;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0 && family_of(names[i]) != family_of(names[i - 1])) row += 6;
    out += swatch(id, x, row, 12, 12, styles[i], "swatch");
    out += fmt::format("<text class=\"legend-label\" x=\"{}\" y=\"{}\">{}</text>\n", x + 18, row + 10,
                       xml_escape(names[i]));
    row += 18;
  }
  height = row - y;
  return out + "</g>\n";
}

struct Grouped {
  std::string id, title, y_label, n_text;
  std::vector<std::string> groups;                         // along the x axis
  std::vector<std::string> series;                         // one bar per method in every group
  std::vector<std::vector<std::optional<double>>> values;  // [group][series]; nullopt: no episodes
  double y_max = 1, y_step = 0.25;
  bool counts = false;  // integer values (rounds), labelled without decimals
};

std::string render_grouped(const Grouped& c, const Metrics& m, const ChartOptions& o) {
  const auto styles = method_styles(c.series);
  const std::size_t ns = std::max<std::size_t>(1, c.series.size()), ng = std::max<std::size_t>(1, c.groups.size());
  const double bar_w = ns <= 4 ? 32 : ns <= 8 ? 22 : ns <= 12 ? 16 : 13;
  double legend_w = 0;
  for (const auto& name : c.series) legend_w = std::max(legend_w, text_width(name, 11));
  const double plot_x = k_pad + 52, plot_top = 34, plot_h = 260;
  // Groups share what the legend leaves of the minimum width, so that a chart of few bars is not a sliver.
  double group_w = static_cast<double>(ns) * bar_w + std::max(24.0, 2 * bar_w);
  group_w = std::max(group_w, (k_min_width - plot_x - 28 - 18 - legend_w - k_pad) / static_cast<double>(ng));
  for (const auto& g : c.groups) group_w = std::max(group_w, text_width(g, 12) + 16);
  const double plot_w = static_cast<double>(ng) * group_w;
  const double base_y = plot_top + plot_h;
  const bool labelled = ns * ng <= kMaxLabelledBars;
  const bool upright = bar_w - 2 >= text_width("0.00", 10);
  auto y_of = [&](double v) { return base_y - v / c.y_max * plot_h; };
  auto text_of = [&](double v) { return c.counts ? fmt::format("{:.0f}", v) : f2(v); };

  std::string body;
  for (double t = 0; t <= c.y_max + 1e-9; t += c.y_step) {
    body += fmt::format(
        "<line class=\"grid\" x1=\"{}\" y1=\"{:.1f}\" x2=\"{}\" y2=\"{:.1f}\" stroke=\"{}\"/>"
        "<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n",
        plot_x, y_of(t), plot_x + plot_w, y_of(t), t == 0 ? "#333" : "#ddd", plot_x - 6, y_of(t) + 4,
        c.counts ? fmt::format("{:.0f}", t) : f2(t));
  }
  body += fmt::format(
      "<text class=\"axis-title\" transform=\"rotate(-90 {0} {1})\" x=\"{0}\" y=\"{1}\" text-anchor=\"middle\" "
      "font-size=\"12\">{2}</text>\n",
      k_pad + 8, plot_top + plot_h / 2, xml_escape(c.y_label));
  for (std::size_t g = 0; g < c.groups.size(); ++g) {
    const double gx = plot_x + static_cast<double>(g) * group_w + (group_w - static_cast<double>(ns) * bar_w) / 2;
    for (std::size_t s = 0; s < c.series.size(); ++s) {
      const auto& v = c.values[g][s];
      const double x = gx + static_cast<double>(s) * bar_w, w = bar_w - 2, cx = x + w / 2;
      const std::string tip = fmt::format("{}, {}: {}", c.series[s], c.groups[g], v ? text_of(*v) : "no episodes");
      double top = base_y;
      if (v) {
        const bool zero = *v <= 0;
        top = zero ? base_y - 2 : y_of(*v);
        body += fmt::format(
            "<g class=\"bar{}\" data-series=\"{}\" data-group=\"{}\" data-value=\"{}\"><title>{}</title>\n",
            zero ? " zero" : "", xml_escape(c.series[s]), xml_escape(c.groups[g]), text_of(*v), xml_escape(tip));
        body += swatch(c.id, x, top, w, base_y - top, styles[s], "bar-rect");
        body += "</g>\n";
      }
      if (!labelled && v && *v > 0) continue;
      const std::string label = v ? text_of(*v) : "n/a";
      const char* colour = v ? "#222" : "#888";
      if (upright || c.counts)
        body += fmt::format(
            "<text class=\"value{}\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" font-size=\"10\" "
            "fill=\"{}\">{}</text>\n",
            v ? "" : " missing", cx, top - 4, colour, label);
      else
        body += fmt::format(
            "<text class=\"value{0}\" transform=\"rotate(-90 {1:.1f} {2:.1f})\" x=\"{1:.1f}\" y=\"{2:.1f}\" "
            "dy=\"0.35em\" font-size=\"10\" fill=\"{3}\">{4}</text>\n",
            v ? "" : " missing", cx, top - 4, colour, label);
    }
    body += fmt::format(
        "<text class=\"group-label\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" font-size=\"12\">{}</text>\n",
        plot_x + (static_cast<double>(g) + 0.5) * group_w, base_y + 20, xml_escape(c.groups[g]));
  }
  double legend_h = 0;
  const double legend_x = plot_x + plot_w + 28;
  body += legend(c.id, legend_x, plot_top - 6, c.series, styles, legend_h);
  const double body_w = legend_x + 18 + legend_w + k_pad;
  const double body_h = std::max(base_y + 34, plot_top + legend_h + 8);
  return document(c.id, body_w, body_h, c.title, caption_text(m, o, c.n_text), body);
}

std::vector<std::string> method_names(const Metrics& m) {
  std::vector<std::string> out;
  for (const auto& mm : m.methods) out.push_back(mm.method);
  return out;
}

}  // namespace

std::vector<MethodStyle> method_styles(const std::vector<std::string>& methods) {
  // Hues for families after the blue of text2reaction's and the greys of the planners: orange, green, red, purple,
  // brown, pink, olive, teal, indigo, gold; past ten families they repeat hatched.
  struct Hue {
    double hue, saturation, lightness;  // the lightness of a family of one
  };
  static const std::vector<Hue> hues = {{28, 0.85, 0.52}, {125, 0.5, 0.45}, {355, 0.7, 0.52}, {280, 0.45, 0.52},
                                        {20, 0.4, 0.36},  {325, 0.7, 0.68}, {65, 0.6, 0.40},  {178, 0.6, 0.38},
                                        {245, 0.45, 0.6}, {45, 0.9, 0.55}};
  std::vector<std::string> families;
  std::map<std::string, std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < methods.size(); ++i) {
    auto f = family_of(methods[i]);
    if (!members.count(f)) families.push_back(f);
    members[f].push_back(i);
  }
  std::vector<MethodStyle> out(methods.size());
  std::size_t next_hue = 0;
  for (const auto& f : families) {
    const auto& idx = members[f];
    const std::size_t k = idx.size();
    double hue = 212, sat = 0.62, l0 = 0.27, l1 = 0.80, shift = 14, single = 0.27;
    bool hatch_all = false;
    if (f == "baseline") {
      hue = 0, sat = 0, l0 = 0.30, l1 = 0.72, shift = 0, single = 0.45;
    } else if (f != "text2reaction") {
      const Hue& h = hues[next_hue % hues.size()];
      hue = h.hue, sat = h.saturation, single = h.lightness;
      hatch_all = next_hue >= hues.size();
      ++next_hue;
      l0 = 0.40, l1 = 0.72, shift = 8;
    }
    for (std::size_t j = 0; j < k; ++j) {
      const double t = k == 1 ? 0.0 : static_cast<double>(j) / static_cast<double>(k - 1);
      const double l = k == 1 ? single : l0 + (l1 - l0) * t;
      MethodStyle& s = out[idx[j]];
      s.fill = hsl(hue + shift * t, sat, l);
      s.stroke = hsl(hue + shift * t, sat, std::max(0.12, l - 0.22));
      s.hatched = hatch_all || (k >= 3 && j % 2 == 1);
    }
  }
  return out;
}

std::string render_bar_chart_svg(const Metrics& m, const std::string& metric, const ChartOptions& o) {
  const bool spl = metric == "SPL";
  Grouped c;
  c.id = spl ? "spl" : "sr";
  c.title = spl ? "Success weighted by path length (SPL) per interference type (Table I)"
                : "Success rate (SR) per interference type (Table I)";
  c.y_label = spl ? "SPL" : "SR";
  auto types = present_types(m);
  c.series = method_names(m);
  std::vector<std::size_t> per_method, per_type;
  for (const auto& mm : m.methods) per_method.push_back(mm.all.n);
  for (const auto& t : types) {
    c.groups.push_back(interference_type_title(t));
    std::vector<std::optional<double>> row;
    for (const auto& mm : m.methods) {
      auto it = mm.by_type.find(t);
      if (it == mm.by_type.end() || it->second.n == 0) {
        row.push_back(std::nullopt);
        continue;
      }
      row.push_back(spl ? it->second.spl() : it->second.sr());
      per_type.push_back(it->second.n);
    }
    c.values.push_back(std::move(row));
  }
  c.n_text = fmt::format("n = {} episodes per method", count_range(per_method));
  if (types.size() > 1 && !per_type.empty()) c.n_text += fmt::format(" ({} per type)", count_range(per_type));
  return render_grouped(c, m, o);
}

std::string render_per_task_chart_svg(const Metrics& m, const ChartOptions& o) {
  Grouped c;
  c.id = "per-task";
  c.title = "Successful rounds per task (Table IV)";
  c.y_label = "successful rounds";
  c.series = method_names(m);
  c.counts = true;
  std::vector<std::string> groups;
  for (const auto& mm : m.methods)
    for (const auto& [g, r] : mm.by_group)
      if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  std::sort(groups.begin(), groups.end());
  std::vector<std::size_t> rounds;
  double most = 1;
  for (const auto& g : groups) {
    c.groups.push_back(g);
    std::vector<std::optional<double>> row;
    for (const auto& mm : m.methods) {
      auto it = mm.by_group.find(g);
      if (it == mm.by_group.end() || it->second.n == 0) {
        row.push_back(std::nullopt);
        continue;
      }
      row.push_back(static_cast<double>(it->second.successes));
      rounds.push_back(it->second.n);
      most = std::max(most, static_cast<double>(it->second.n));
    }
    c.values.push_back(std::move(row));
  }
  c.y_step = std::max(1.0, std::ceil(most / 5));
  c.y_max = c.y_step * std::ceil(most / c.y_step);
  c.n_text = fmt::format("n = {} rounds per task and method", count_range(rounds));
  return render_grouped(c, m, o);
}

std::string render_seen_unseen_chart_svg(const Metrics& m, const ChartOptions& o) {
  const std::string id = "seen-unseen";
  const auto names = method_names(m);
  const auto styles = method_styles(names);
  const MethodStyle ssr{"#2f6db0", "#1d4572", false}, usr{"#f08a24", "#9a520d", false};
  double name_w = 0;
  for (const auto& n : names) name_w = std::max(name_w, text_width(n, 11));
  const double plot_x = k_pad + name_w + 26, plot_w = 440, bar_h = 10, top = 40;
  std::string body = fmt::format("<g class=\"legend\">{}<text x=\"{}\" y=\"10\">SSR (seen)</text>\n{}",
                                 swatch(id, plot_x, 0, 12, 12, ssr, "swatch"), plot_x + 18,
                                 swatch(id, plot_x + 110, 0, 12, 12, usr, "swatch"));
  body += fmt::format("<text x=\"{}\" y=\"10\">USR (unseen)</text></g>\n", plot_x + 128);
  double y = top;
  std::vector<std::size_t> seen_n, unseen_n;
  std::string bars;
  for (std::size_t i = 0; i < m.methods.size(); ++i) {
    const auto& mm = m.methods[i];
    if (i > 0 && family_of(names[i]) != family_of(names[i - 1])) y += 6;
    bars += swatch(id, k_pad, y + bar_h - 5, 10, 10, styles[i], "swatch");
    bars += fmt::format("<text class=\"method-label\" x=\"{}\" y=\"{:.1f}\">{}</text>\n", k_pad + 16, y + bar_h + 4,
                        xml_escape(mm.method));
    const Rates* rates[2] = {&mm.seen, &mm.unseen};
    for (int k = 0; k < 2; ++k) {
      const Rates& r = *rates[k];
      const double by = y + k * (bar_h + 2);
      const char* what = k == 0 ? "SSR" : "USR";
      if (r.n == 0) {
        bars += fmt::format(
            "<text class=\"value missing\" x=\"{}\" y=\"{:.1f}\" font-size=\"10\" fill=\"#888\">n/a</text>\n",
            plot_x + 4, by + 9);
        continue;
      }
      (k == 0 ? seen_n : unseen_n).push_back(r.n);
      const double v = r.sr(), w = v <= 0 ? 2 : v * plot_w;
      bars += fmt::format(
          "<g class=\"bar{}\" data-series=\"{}\" data-group=\"{}\" data-value=\"{}\"><title>{} {}: "
          "{} ({} episodes)</title>\n",
          v <= 0 ? " zero" : "", xml_escape(mm.method), what, f2(v), xml_escape(mm.method), what, f2(v), r.n);
      bars += swatch(id, plot_x, by, w, bar_h, k == 0 ? ssr : usr, "bar-rect") + "</g>\n";
      bars += fmt::format("<text class=\"value\" x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"10\">{}</text>\n",
                          plot_x + w + 4, by + 9, f2(v));
    }
    y += 2 * bar_h + 14;
  }
  for (int k = 0; k <= 4; ++k) {
    const double x = plot_x + k * plot_w / 4;
    body += fmt::format(
        "<line class=\"grid\" x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"{3}\"/>"
        "<text x=\"{0:.1f}\" y=\"{4:.1f}\" text-anchor=\"middle\">{5:.2f}</text>\n",
        x, top - 6, y, k == 0 ? "#333" : "#ddd", y + 14, k * 0.25);
  }
  body += bars;
  body += fmt::format(
      "<text class=\"axis-title\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" "
      "font-size=\"12\">success rate</text>\n",
      plot_x + plot_w / 2, y + 32);
  const std::string n_text =
      fmt::format("n = {} seen + {} unseen episodes per method", count_range(seen_n), count_range(unseen_n));
  return document(id, plot_x + plot_w + 44 + k_pad, y + 42,
                  "Success rates on seen and unseen tasks, SSR and USR (Table III)", caption_text(m, o, n_text), body);
}

std::vector<ChartFile> render_charts(const Metrics& m, const std::vector<TableKind>& tables, const ChartOptions& o) {
  std::vector<ChartFile> out = {{"sr.svg", render_bar_chart_svg(m, "SR", o)},
                                {"spl.svg", render_bar_chart_svg(m, "SPL", o)}};
  auto has = [&](TableKind k) { return std::find(tables.begin(), tables.end(), k) != tables.end(); };
  if (has(TableKind::PerTask)) out.push_back({"per_task.svg", render_per_task_chart_svg(m, o)});
  if (has(TableKind::SeenUnseen)) out.push_back({"seen_unseen.svg", render_seen_unseen_chart_svg(m, o)});
  return out;
}

}  // namespace t2r::bench
