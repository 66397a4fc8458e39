#include "scenarios/interaction/interaction_view.h"

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "scenarios/report/overlay_drawing.h"

namespace seeksim::scenarios {

std::string StateName(planner::InteractionState state) {
  switch (state) {
    case planner::InteractionState::kWaiting: return "waiting";
    case planner::InteractionState::kSelected: return "selected";
    case planner::InteractionState::kConfirmed: return "confirmed";
    case planner::InteractionState::kMoving: return "moving";
    case planner::InteractionState::kDone: return "done";
  }
  return "?";
}

cv::Mat DrawFeedback(const sim::RgbdFrame& frame, const planner::InteractionStateMachine& fsm,
                     const std::optional<planner::PointingRay>& ray, double time_s) {
  const cv::Scalar kRed(40, 40, 230), kOrange(0, 150, 255), kWhite(235, 235, 235), kGrey(150, 150, 150),
      kCyan(230, 210, 40), kYellow(0, 230, 255), kGreen(60, 220, 60), kMagenta(220, 60, 220);
  cv::Mat image;
  cv::cvtColor(frame.rgb, image, cv::COLOR_RGB2BGR);
  const planner::WorldModel& w = fsm.world();
  const double table_z = w.table_point_B.z();

  for (size_t i = 0; i < w.areas.size(); ++i) {
    const Eigen::AlignedBox2d& f = w.areas[i].footprint;
    const bool active = fsm.area() && *fsm.area() == static_cast<int>(i);
    const Eigen::Vector3d c[4] = {{f.min().x(), f.min().y(), table_z}, {f.max().x(), f.min().y(), table_z},
                                  {f.max().x(), f.max().y(), table_z}, {f.min().x(), f.max().y(), table_z}};
    for (int k = 0; k < 4; ++k) Line3d(image, frame, c[k], c[(k + 1) % 4], active ? kRed : kCyan, active ? 3 : 2);
    const Eigen::Vector3d centre(f.center().x(), f.center().y(), table_z);
    if (const auto p = ProjectToImage(frame, centre)) Label(image, w.areas[i].verb, *p, active ? kRed : kCyan);
  }
  for (size_t i = 0; i < w.objects.size(); ++i) {
    const planner::WorldObject& o = w.objects[i];
    const bool selected = fsm.selected() && *fsm.selected() == static_cast<int>(i);
    const bool pointed = fsm.pointed() && *fsm.pointed() == static_cast<int>(i);
    const cv::Scalar colour = selected ? kRed : pointed ? kOrange : o.movable ? kWhite : kGrey;
    Box3d(image, frame, o.centre_B, o.size, colour, selected ? 3 : o.movable ? 2 : 1);
    if (const auto p = ProjectToImage(frame, o.centre_B + Eigen::Vector3d(0, 0, 0.5 * o.size.z() + 0.02)))
      Label(image, o.name, *p + cv::Point(-15, -18), colour, 0.45);
  }
  if (ray) {
    const Eigen::Vector3d end = fsm.ray_hit() ? *fsm.ray_hit() : ray->origin_B + 1.0 * ray->direction_B;
    Line3d(image, frame, ray->origin_B, end, kYellow, 2);
    if (const auto p = ProjectToImage(frame, ray->origin_B)) cv::circle(image, *p, 5, kGreen, -1, cv::LINE_AA);
    if (fsm.ray_hit()) {
      if (const auto p = ProjectToImage(frame, *fsm.ray_hit())) cv::drawMarker(image, *p, kMagenta, cv::MARKER_CROSS, 18, 2);
    }
  }
  char header[160];
  const std::string object = fsm.selected() ? " " + w.objects[*fsm.selected()].name : "";
  std::snprintf(header, sizeof header, "t = %5.2f s   state %d: %s%s%s", time_s, static_cast<int>(fsm.state()),
                StateName(fsm.state()).c_str(), object.c_str(), ray ? "" : "   (no hand)");
  Label(image, header, {8, 8}, kWhite, 0.6);
  if (fsm.command()) Label(image, *fsm.command(), {8, image.rows - 40}, kRed, 0.9);
  return image;
}

}  // namespace seeksim::scenarios
