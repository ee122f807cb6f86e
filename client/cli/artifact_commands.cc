// maps export NAME --file PATH and maps import PATH: map artifacts between a daemon and a file.
#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.h"
#include "output.h"
#include "output_file.h"
#include "text.h"

namespace foothold::cli {

int MapsExportFile(Context& ctx, const Args& args) {
  const std::string usage = "maps export NAME --file PATH";
  if (absl::Status s = Expect(args, 1, usage, {"file"}); !s.ok()) return UsageError(s);
  const std::string path = *args.Get("file");
  // Checked before asking the server, so a bad path costs no export.
  if (absl::Status writable = CheckOutputFile("--file", path); !writable.ok()) {
    return ReportError(writable);
  }
  absl::StatusOr<Client::Artifact> artifact = ctx.client->ExportArtifact(args.positionals()[0]);
  if (!artifact.ok()) return ReportError(artifact.status());
  if (absl::Status written = WriteOutputFile("--file", path, artifact->bytes); !written.ok()) {
    return ReportError(written);
  }
  if (ctx.json) {
    PrintJson({{"map", args.positionals()[0]},
               {"file", path},
               {"bytes", artifact->bytes.size()},
               {"content_id", artifact->content_id}});
  } else {
    std::cout << "exported map '" << args.positionals()[0] << "' to " << path << " ("
              << artifact->bytes.size() << " bytes, content id "
              << artifact->content_id.substr(0, 12) << ")\n";
  }
  return kOk;
}

int MapsImport(Context& ctx, const Args& args) {
  if (absl::Status s = Expect(args, 1, "maps import PATH [--name NAME]", {"name"}); !s.ok()) {
    return UsageError(s);
  }
  const std::string& path = args.positionals()[0];
  if (absl::Status readable = CheckInputFile(path); !readable.ok()) return ReportError(readable);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in) return ReportError(absl::NotFoundError("cannot read " + path));
  // The daemon verifies the checksum and everything else; a truncated file is refused there.
  absl::StatusOr<v1::ImportArtifactResponse> imported =
      ctx.client->ImportArtifact(bytes.str(), args.Get("name").value_or(""));
  if (!imported.ok()) return ReportError(imported.status());
  if (ctx.json) {
    nlohmann::json j = MapRecordJson(imported->map());
    j["existing"] = imported->existing();
    j["content_id"] = imported->content_id();
    PrintJson(j);
  } else {
    std::cout << (imported->existing() ? "already here: map '" : "imported map '")
              << imported->map().name() << "' (" << imported->map().blob_bytes()
              << " bytes, content id " << imported->content_id().substr(0, 12) << ")\n";
  }
  return kOk;
}

}  // namespace foothold::cli
