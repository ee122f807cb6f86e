// Pictures of plans and maps (--svg FILE, --html FILE): what to fetch besides the plan (the
// map record, its surface, the robot's joint order) and where to write. The drawing itself
// is client/render.
#ifndef FOOTHOLD_CLIENT_CLI_PICTURES_H_
#define FOOTHOLD_CLIENT_CLI_PICTURES_H_

#include <string>

#include "absl/status/statusor.h"
#include "args.h"
#include "commands.h"

namespace foothold::cli {

struct PictureFiles {
  std::string svg;  // empty: none
  std::string html;
  bool any() const { return !svg.empty() || !html.empty(); }
};

// --svg and --html, their paths checked (CheckOutputFile) before anything is asked of the
// server. InvalidArgument when both name the same file.
absl::StatusOr<PictureFiles> PictureFilesFromFlags(const Args& args);

// Draws and writes a recovery plan's strip (--svg) and player (--html); prints one line per
// file for people (nothing with --json, whose stdout is the plan).
absl::Status WriteRecoveryPictures(Context& ctx, const PictureFiles& files, const std::string& map,
                                   const v1::RecoveryQuery& query, const v1::RecoveryPlan& plan);
absl::Status WriteKStepPlanPictures(Context& ctx, const PictureFiles& files, const std::string& map,
                                    Point2 start, Point2 direction, const v1::KStepPlan& plan);

// A kstep-gravity plan: the flights as parabolas (--svg), flown at the plan's timing (--html).
absl::Status WriteGravityPlanPictures(Context& ctx, const PictureFiles& files,
                                      const std::string& map, Point2 start, Point2 velocity,
                                      const v1::KStepGravityPlan& plan);

// foothold maps render NAME [--svg FILE] [--html FILE]
int MapsRender(Context& ctx, const Args& args);

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_PICTURES_H_
