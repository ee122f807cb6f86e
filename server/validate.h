// Input checks shared by the services. Every message names the field it is about, using the
// proto field path ("spec.kstep.ds"), and shows the offending value.
#ifndef FOOTHOLD_SERVER_VALIDATE_H_
#define FOOTHOLD_SERVER_VALIDATE_H_

#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "foothold/v1/common.pb.h"
#include "server/fmt_absl.h"

namespace foothold::server {

// Names of surfaces and maps: 1-128 of [A-Za-z0-9._-], not starting with '.' or '-'.
absl::Status ValidateName(std::string_view field, std::string_view value);
// A finite number.
absl::Status ValidateFinite(std::string_view field, double value);
absl::Status ValidateVec2(std::string_view field, const v1::Vec2& v);
// A value for an error message: QuoteText (text/quote.h), the one helper for user text.
std::string Quote(std::string_view value);

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_VALIDATE_H_
