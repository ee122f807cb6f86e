// libFuzzer: what the CLI parses from people (client/cli): a batch line, a start/goal file,
// a recovery query object, numbers and tuples. The first byte picks the parser. Each input is
// parsed or refused with a message; a refusal quotes at most a bounded part of the input.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "batch_line.h"
#include "recovery_query.h"
#include "text.h"
#include "text/json_text.h"
#include "text/numbers.h"

namespace {

void CheckRefusal(const absl::Status& s) {
  if (!s.ok() && (s.message().empty() || s.message().size() > 2048)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (!foothold::cli::IsUtf8(text)) return 0;  // the CLI refuses non-UTF-8 before parsing
  namespace cli = foothold::cli;
  switch (data[0] % 4) {
    case 0: {
      foothold::v1::PlanBatchItem item;
      nlohmann::json id;
      CheckRefusal(cli::ParseBatchLine(text, "map", 1, &item, &id));
      break;
    }
    case 1: {
      foothold::v1::Configuration q;
      CheckRefusal(cli::ConfigurationFromText("--start", "'start.json'", text, &q));
      break;
    }
    case 2: {
      absl::StatusOr<nlohmann::json> doc = foothold::ParseJsonText(text);
      CheckRefusal(doc.status());
      if (doc.ok()) {
        foothold::v1::RecoveryQuery query;
        CheckRefusal(cli::RecoveryQueryFromJson(*doc, &query));
      }
      break;
    }
    default: {
      CheckRefusal(foothold::ParseNumber("--step", text).status());
      CheckRefusal(foothold::ParseTuple("--goal", text, 3).status());
      break;
    }
  }
  return 0;
}
