// K-step pictures (thesis figures 5-5 and 5-6): the room and its obstacles, the goal disc, and
// either a plan (start, flight segments, numbered bounce points) or a map (the discretised
// surface points coloured by their k-step number, with a legend).
#ifndef FOOTHOLD_CLIENT_RENDER_KSTEP_FIGURE_H_
#define FOOTHOLD_CLIENT_RENDER_KSTEP_FIGURE_H_

#include <optional>
#include <string>
#include <vector>

#include "foothold/v1/maps.pb.h"
#include "foothold/v1/planner.pb.h"
#include "surface_shape.h"

namespace foothold::render {

struct KStepScene {
  std::string title;
  SurfaceShape surface;
  Point goal;
  double goal_radius = 0.0;
};

// How a K-step picture maps the world: the surface's box with a margin, `width` px wide.
Viewport KStepViewport(const KStepScene& scene, double width, double left = 0, double top = 0);
inline constexpr double kKStepWidth = 800;
inline constexpr double kKStepHeader = 50;
inline constexpr const char* kKStepGoalColour = "#2a8f3a";

// The goal disc (class "goal"), shared by the K-step and K-step-gravity pictures.
void DrawGoalDisc(XmlWriter& svg, const Viewport& view, const KStepScene& scene);

// Per surface point: the fewest contacts still needed after leaving it (its best departure's
// k; 0: it sees the goal), nullopt when no departure reaches the goal.
std::vector<std::optional<int>> PointKNumbers(const v1::KStepExport& e);

// The <svg> element of a plan: `direction` is the query's (an arrow at the start). When
// `robot_marker` it also holds a marker id="robot" at the start, for the player to move.
std::string KStepPlanSvgElement(const KStepScene& scene, const v1::KStepPlan& plan, Point direction,
                                bool robot_marker = false);
// The <svg> element of a map; every point is a circle with class "point" and data-k.
std::string KStepMapSvgElement(const KStepScene& scene, const v1::KStepExport& e);

// Standalone files: the XML declaration and the element.
std::string KStepPlanSvg(const KStepScene& scene, const v1::KStepPlan& plan, Point direction);
std::string KStepMapSvg(const KStepScene& scene, const v1::KStepExport& e);

}  // namespace foothold::render

#endif  // FOOTHOLD_CLIENT_RENDER_KSTEP_FIGURE_H_
