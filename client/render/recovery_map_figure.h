// A recovery map has no geometry worth drawing from its export (the poses stay in the
// server): the picture is what the export honestly holds, a bar chart of vertices and edges
// per contact state, headed by the robot, ground, lattice step and build limits.
#ifndef FOOTHOLD_CLIENT_RENDER_RECOVERY_MAP_FIGURE_H_
#define FOOTHOLD_CLIENT_RENDER_RECOVERY_MAP_FIGURE_H_

#include <string>

#include "foothold/v1/maps.pb.h"

namespace foothold::render {

// The <svg> element; one <g class="state" data-state=..> per contact state.
std::string RecoveryMapSvgElement(const std::string& title, const v1::RecoveryExport& e);
std::string RecoveryMapSvg(const std::string& title, const v1::RecoveryExport& e);
// The chart and a table of the same numbers.
std::string RecoveryMapHtml(const std::string& title, const v1::RecoveryExport& e);

}  // namespace foothold::render

#endif  // FOOTHOLD_CLIENT_RENDER_RECOVERY_MAP_FIGURE_H_
