#include "render/timeline/Capture.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace velos::render {

std::uint64_t frame_count(const FramePlan& p, double begin, double end) {
  if (!(end >= begin)) return 0;
  // A frame whose time is within a microsecond of the end still shows it.
  const double n = std::floor((end - begin) * p.fps / p.speed + 1e-6) + 1;
  if (!(n <= double(kMaxFrames)))
    throw std::invalid_argument("the span " + std::to_string(begin) + " .. " + std::to_string(end) + " s is more than " +
                                std::to_string(kMaxFrames) + " frames");
  return static_cast<std::uint64_t>(n);
}

StateSource states_of(const Timeline& timeline) {
  return {[&timeline](double t) { return timeline.at(t); }, [&timeline] { return timeline.begin(); }, [&timeline] { return timeline.end(); }};
}

std::uint64_t capture(Renderer& renderer, const DeckModel& model, const StateSource& source, Camera& camera, const FramePlan& plan,
                      FrameSink& sink, const CaptureHooks& hooks) {
  const bool live = static_cast<bool>(hooks.wait_for);
  if (live && !hooks.wait_for(plan.from.value_or(-std::numeric_limits<double>::infinity()))) return 0;
  const double begin = plan.from.value_or(source.begin());
  const double last = plan.to.value_or(live ? std::numeric_limits<double>::infinity() : source.end());
  const std::uint64_t total = live && !plan.to ? 0 : frame_count(plan, begin, last);
  if (!live && total == 0) return 0;
  const double aspect = static_cast<double>(renderer.width()) / renderer.height();
  std::uint64_t k = 0;
  for (;; ++k) {
    const double t = frame_time(plan, begin, k);
    if (t > last + 1e-9) break;
    if (live ? !hooks.wait_for(t) : t > source.end() + 1e-9) break;
    const ViewState state = source.at(t);
    sink.write(renderer.render(state, camera.pose(model, state, aspect)));
    if (hooks.progress) hooks.progress(k + 1, total, t);
  }
  return k;
}

}  // namespace velos::render
