// Pictures of a plan on a kstep-gravity map: the room, the goal, each ballistic flight drawn
// as its parabola (sampled evenly in time), the numbered bounces with the launch speed after
// each, and the start with its velocity. The page (--html) flies a marker along the flights
// at the plan's own timing (slider and play button, time and contacts so far).
#ifndef FOOTHOLD_CLIENT_RENDER_KSTEP_GRAVITY_FIGURE_H_
#define FOOTHOLD_CLIENT_RENDER_KSTEP_GRAVITY_FIGURE_H_

#include <string>
#include <vector>

#include "foothold/v1/planner.pb.h"
#include "kstep_figure.h"

namespace foothold::render {

// Points of a flight at `samples` + 1 evenly spaced times from 0 to its duration.
std::vector<Point> FlightSamples(const v1::BallisticFlight& f, const v1::Vec2& gravity,
                                 int samples);

// `start`, `velocity`: the query's (drawn also when the plan is infeasible).
std::string GravityPlanSvgElement(const KStepScene& scene, const v1::KStepGravityPlan& plan,
                                  Point start, Point velocity, bool robot_marker = false);
std::string GravityPlanSvg(const KStepScene& scene, const v1::KStepGravityPlan& plan, Point start,
                           Point velocity);
std::string GravityPlanHtml(const KStepScene& scene, const v1::KStepGravityPlan& plan, Point start,
                            Point velocity);

}  // namespace foothold::render

#endif  // FOOTHOLD_CLIENT_RENDER_KSTEP_GRAVITY_FIGURE_H_
