// K-step pages: a plan with the robot flying along it (slider and play button, the distance
// flown and the contacts made so far), and a map whose slider shows the points with k-step
// number up to K, the layers in which the map was built backwards from the goal (figure 5-5).
#ifndef FOOTHOLD_CLIENT_RENDER_KSTEP_PLAYER_H_
#define FOOTHOLD_CLIENT_RENDER_KSTEP_PLAYER_H_

#include <string>

#include "kstep_figure.h"

namespace foothold::render {

std::string KStepPlanHtml(const KStepScene& scene, const v1::KStepPlan& plan, Point direction);
std::string KStepMapHtml(const KStepScene& scene, const v1::KStepExport& e);

}  // namespace foothold::render

#endif  // FOOTHOLD_CLIENT_RENDER_KSTEP_PLAYER_H_
