#include "common/ship/RaoTable.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "common/io/CsvReader.hpp"
#include "common/scene/SceneError.hpp"

namespace velos::ship {

using scene::InputError;

namespace {

std::vector<double> unique_sorted(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }), v.end());
  return v;
}

std::size_t index_of(const std::vector<double>& grid, double v) {
  return static_cast<std::size_t>(std::lower_bound(grid.begin(), grid.end(), v - 1e-9) - grid.begin());
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// Position of v in an increasing grid: lower index and weight of the upper one, clamped.
void bracket(const std::vector<double>& g, double v, std::size_t& lo, double& w) {
  if (g.size() == 1 || v <= g.front()) { lo = 0; w = 0.0; return; }
  if (v >= g.back()) { lo = g.size() - 2; w = 1.0; return; }
  lo = static_cast<std::size_t>(std::upper_bound(g.begin(), g.end(), v) - g.begin()) - 1;
  w = (v - g[lo]) / (g[lo + 1] - g[lo]);
}

}  // namespace

RaoTable::RaoTable(const std::string& source, const std::vector<Entry>& entries) : source_(source) {
  if (entries.empty()) throw InputError(source, 0, 0, "no RAO entries", "rows of omega, heading, dof, amplitude, phase");
  std::vector<double> w, h;
  for (const auto& e : entries) {
    if (e.dof < 1 || e.dof > 6) throw InputError(source, e.line, 1, "dof " + std::to_string(e.dof), "a DOF in 1..6");
    if (!(e.omega > 0.0)) throw InputError(source, e.line, 1, "omega " + num(e.omega), "a positive wave frequency, rad/s");
    w.push_back(e.omega);
    h.push_back(std::fmod(std::fmod(e.heading_deg, 360.0) + 360.0, 360.0));
  }
  omegas_ = unique_sorted(w);
  headings_ = unique_sorted(h);
  const std::size_t nw = omegas_.size(), nh = headings_.size();
  values_.assign(6 * nw * nh, {});
  std::vector<int> seen(values_.size(), 0), first_of(values_.size(), -1);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const auto& e = entries[k];
    const std::size_t cell = (static_cast<std::size_t>(e.dof - 1) * nh + index_of(headings_, h[k])) * nw + index_of(omegas_, e.omega);
    if (seen[cell]) {
      // Tables often list both ends of the circle (0 and 360, or -180 and 180): the same heading,
      // accepted when the two rows agree.
      const bool other_end = e.heading_deg != entries[static_cast<std::size_t>(first_of[cell])].heading_deg;
      if (other_end && std::abs(e.h - values_[cell]) <= 1e-6 * std::max(1.0, std::abs(e.h))) continue;
      throw InputError(source, e.line, 1, "dof " + std::to_string(e.dof) + " at omega " + num(e.omega) + ", heading " + num(e.heading_deg) + " given twice (also line " + std::to_string(seen[cell]) + ")", "one row per omega, heading and dof");
    }
    seen[cell] = e.line;
    first_of[cell] = static_cast<int>(k);
    values_[cell] = e.h;
  }
  for (int dof = 1; dof <= 6; ++dof)
    for (std::size_t ih = 0; ih < nh; ++ih)
      for (std::size_t iw = 0; iw < nw; ++iw)
        if (!seen[(static_cast<std::size_t>(dof - 1) * nh + ih) * nw + iw])
          throw InputError(source, 0, 0, "no entry for dof " + std::to_string(dof) + " at heading " + num(headings_[ih]) + " deg, omega " + num(omegas_[iw]) + " rad/s", "every dof 1..6 at every heading and frequency of the table");
  // The table covers the circle if its headings are evenly spaced all round (e.g. 0, 30, ..., 330).
  if (nh >= 3) {
    const double step = headings_[1] - headings_[0];
    wraps_ = std::abs(headings_.back() + step - headings_.front() - 360.0) < 1e-6;
  }
}

std::complex<double> RaoTable::grid(int dof, std::size_t ih, std::size_t iw) const {
  return values_[(static_cast<std::size_t>(dof - 1) * headings_.size() + ih) * omegas_.size() + iw];
}

bool RaoTable::covers_heading(double heading_deg) const {
  if (wraps_) return true;
  const double h = std::fmod(std::fmod(heading_deg, 360.0) + 360.0, 360.0);
  return h >= headings_.front() - 1e-9 && h <= headings_.back() + 1e-9;
}

std::complex<double> RaoTable::at(int dof, double omega, double heading_deg) const {
  std::size_t iw = 0;
  double ww = 0.0;
  bracket(omegas_, omega, iw, ww);
  const std::size_t iw1 = omegas_.size() > 1 ? iw + 1 : iw;
  auto at_heading = [&](std::size_t ih) {
    return (1.0 - ww) * grid(dof, ih, iw) + ww * grid(dof, ih, iw1);
  };
  const double h = std::fmod(std::fmod(heading_deg, 360.0) + 360.0, 360.0);
  if (headings_.size() == 1) return at_heading(0);
  if (wraps_ && (h > headings_.back() || h < headings_.front())) {
    const double span = headings_.front() + 360.0 - headings_.back();
    const double hh = h < headings_.front() ? h + 360.0 : h;
    const double wh = (hh - headings_.back()) / span;
    return (1.0 - wh) * at_heading(headings_.size() - 1) + wh * at_heading(0);
  }
  std::size_t ih = 0;
  double wh = 0.0;
  bracket(headings_, h, ih, wh);
  return (1.0 - wh) * at_heading(ih) + wh * at_heading(ih + 1);
}

RaoTable read_rao_csv(const std::filesystem::path& file) {
  const auto c = io::read_csv_columns(file, {"omega", "heading_deg", "dof", "amplitude", "phase_deg"}, {},
                                      "omega,heading_deg,dof,amplitude,phase_deg");
  const auto& w = c.column("omega");
  const auto& h = c.column("heading_deg");
  const auto& d = c.column("dof");
  const auto& a = c.column("amplitude");
  const auto& p = c.column("phase_deg");
  std::vector<RaoTable::Entry> entries;
  for (std::size_t i = 0; i < c.rows(); ++i) {
    // Checked before the conversion to int: a value outside int's range is undefined behaviour.
    if (d[i] != std::floor(d[i]) || d[i] < 1.0 || d[i] > 6.0)
      throw InputError(c.file, c.lines[i], 1, "dof " + num(d[i]), "an integer DOF in 1..6");
    if (a[i] < 0.0) throw InputError(c.file, c.lines[i], 1, "negative amplitude " + num(a[i]), "an amplitude >= 0 (the sign goes in phase_deg)");
    entries.push_back({w[i], h[i], static_cast<int>(d[i]), std::polar(a[i], p[i] * std::numbers::pi / 180.0), c.lines[i]});
  }
  return RaoTable(c.file, entries);
}

RaoTable read_wamit4(const std::filesystem::path& file, double ulen) {
  const std::string name = file.string();
  if (!(ulen > 0.0)) throw InputError(name, 0, 0, "length scale ULEN " + num(ulen), "a positive ULEN, m");
  std::ifstream in(file);
  if (!in) throw InputError(name, 0, 0, "cannot be opened", "a readable WAMIT .4 file");
  std::vector<RaoTable::Entry> entries;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream s(line);
    double v[7];
    int got = 0;
    while (got < 7 && s >> v[got]) ++got;
    std::string rest;
    if (got != 7 || (s >> rest))
      throw InputError(name, n, 1, "not a row of 7 numbers", "PER HEAD I MOD PHA RE IM");
    for (double x : v)
      if (!std::isfinite(x)) throw InputError(name, n, 1, "a non-finite number", "finite numbers");
    const double per = v[0], head = v[1], mod = v[3], re = v[5], im = v[6];
    if (v[2] != std::floor(v[2]) || v[2] < 1.0 || v[2] > 6.0)  // before the cast: no int holds 1e20
      throw InputError(name, n, 1, "mode " + num(v[2]), "a motion mode I in 1..6");
    const int dof = static_cast<int>(v[2]);
    if (per <= 0.0) continue;  // WAMIT's zero and infinite periods
    if (!std::isfinite(2.0 * std::numbers::pi / per))
      throw InputError(name, n, 1, "period " + num(per) + " s", "a period whose frequency 2 pi / PER is finite");
    if (std::abs(std::hypot(re, im) - mod) > 1e-3 * std::max(1.0, mod))
      throw InputError(name, n, 1, "MOD " + num(mod) + " differs from |RE + i IM| = " + num(std::hypot(re, im)), "a consistent row");
    const double scale = dof >= 4 ? 1.0 / ulen : 1.0;
    entries.push_back({2.0 * std::numbers::pi / per, head, dof, std::complex<double>(re, im) * scale, n});
  }
  return RaoTable(name, entries);
}

}  // namespace velos::ship
