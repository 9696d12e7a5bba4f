#include "common/analysis/Arrivals.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace velos::analysis {

std::vector<Arrival> collect_arrivals(const crowd::Crowd& crowd, const std::vector<std::string>& group_names) {
  // Avatars (participants of a live session, ids after the crowd's) are not among the evacuees.
  const auto avatars = static_cast<std::size_t>(std::count(crowd.role.begin(), crowd.role.end(), crowd::AgentRole::Avatar));
  std::vector<Arrival> out(crowd.size() - avatars);
  for (std::size_t i = 0; i < crowd.size(); ++i) {
    if (crowd.role[i] == crowd::AgentRole::Avatar) continue;
    Arrival& a = out[crowd.id[i]];  // by id, whatever slot the agent is in
    a.agent = crowd.id[i];
    a.group = group_names.at(a.agent);
    a.t_start = crowd.start_time[i] >= 0.0 ? crowd.start_time[i] : crowd.response_time[i];
    if (crowd.status[i] == crowd::AgentStatus::Arrived) a.t_arrival = crowd.arrival_time[i];
    a.mii_count = crowd.mii_count[i];
    a.time_lost = crowd.time_in_mii[i] + crowd.time_slowed[i];
  }
  return out;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

TravelTimeStats travel_time_stats(const std::vector<Arrival>& arrivals) {
  std::vector<double> times;
  TravelTimeStats s;
  for (const auto& a : arrivals)
    if (a.t_arrival) {
      times.push_back(*a.t_arrival - a.t_start);
      s.last_arrival = std::max(s.last_arrival, *a.t_arrival);
    }
  s.agents = arrivals.size();
  s.arrived = times.size();
  if (times.empty()) return s;
  double sum = 0.0;
  for (double t : times) sum += t;
  s.mean = sum / static_cast<double>(times.size());
  s.p50 = percentile(times, 0.50);
  s.p95 = percentile(times, 0.95);
  s.max = *std::max_element(times.begin(), times.end());
  return s;
}

void write_arrival_row(std::ostream& out, const Arrival& a) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%u,%s,%.6f,", a.agent, a.group.c_str(), a.t_start);
  out << buf;
  if (a.t_arrival) {
    std::snprintf(buf, sizeof buf, "%.6f", *a.t_arrival);
    out << buf;
  }
  std::snprintf(buf, sizeof buf, ",%u,%.6f\n", a.mii_count, a.time_lost);
  out << buf;
}

void write_arrivals_csv(std::ostream& out, const std::vector<Arrival>& arrivals) {
  out << "agent,group,t_start,t_arrival,mii_count,time_lost_s\n";
  for (const auto& a : arrivals) write_arrival_row(out, a);
}

}  // namespace velos::analysis
