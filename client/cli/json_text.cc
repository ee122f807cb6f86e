#include "json_text.h"

#include "core/common/json_text.h"

namespace foothold::cli {

absl::StatusOr<nlohmann::json> ParseJsonText(std::string_view text) {
  return foothold::ParseJsonText(text);
}

}  // namespace foothold::cli
