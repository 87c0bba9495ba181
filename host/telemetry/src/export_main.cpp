// haptos-export: a .htrec recording as CSV tables (csv_export.hpp). `--kind K` writes one table to
// --out FILE or stdout; without --kind, --out DIR receives one <kind>.csv per kind recorded.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <string>

#include "haptos/telemetry/csv_export.hpp"
#include "haptos/telemetry/recording.hpp"

namespace {

namespace tel = haptos::telemetry;
namespace wire = haptos::wire;

constexpr int kExitUsage = 2;
constexpr int kExitBadFile = 1;

// Every kind in the recording into its own file in dir; returns the number of tables written.
std::size_t export_all(tel::RecordingReader& reader, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::map<wire::FrameKind, std::ofstream> tables;
  tel::RecordedFrame frame;
  while (reader.next(frame)) {
    auto it = tables.find(frame.frame.kind);
    if (it == tables.end()) {
      const std::filesystem::path file =
          dir / (std::string(tel::kind_name(frame.frame.kind)) + ".csv");
      std::ofstream out(file);
      if (!out) {
        throw tel::RecordingError(file.string() + ": cannot create");
      }
      out << tel::csv_header(frame.frame.kind) << '\n';
      it = tables.emplace(frame.frame.kind, std::move(out)).first;
    }
    it->second << tel::csv_row(frame) << '\n';
  }
  return tables.size();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"haptos-export: a .htrec recording as CSV, one table per frame kind"};
  std::string in_path;
  std::string kind_text;
  std::string out_path;
  app.add_option("recording", in_path, "the .htrec file")->required();
  app.add_option("--kind", kind_text, "one kind only: " + tel::kind_names());
  app.add_option(
      "--out", out_path,
      "with --kind: the CSV file (default stdout); without: the directory for <kind>.csv");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "haptos-export: %s\n", e.what());
    return kExitUsage;
  }
  std::optional<wire::FrameKind> kind;
  if (!kind_text.empty()) {
    kind = tel::kind_from_name(kind_text);
    if (!kind) {
      std::fprintf(stderr, "haptos-export: --kind: unknown kind '%s' (known: %s)\n",
                   kind_text.c_str(), tel::kind_names().c_str());
      return kExitUsage;
    }
  } else if (out_path.empty()) {
    std::fprintf(stderr, "haptos-export: give --kind K (one table) or --out DIR (all tables)\n");
    return kExitUsage;
  }
  try {
    tel::RecordingReader reader(in_path);
    if (!kind) {
      const std::size_t tables = export_all(reader, out_path);
      std::fprintf(stderr, "haptos-export: %zu tables in %s\n", tables, out_path.c_str());
      return 0;
    }
    if (out_path.empty()) {
      tel::export_csv(reader, *kind, std::cout);
      return std::cout.good() ? 0 : kExitBadFile;
    }
    const std::filesystem::path tmp = out_path + ".tmp";
    {
      std::ofstream out(tmp);
      if (!out) {
        throw tel::RecordingError(tmp.string() + ": cannot create");
      }
      tel::export_csv(reader, *kind, out);
      if (!out.flush()) {
        throw tel::RecordingError(tmp.string() + ": write failed");
      }
    }
    std::filesystem::rename(tmp, out_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "haptos-export: %s\n", e.what());
    std::error_code ec;
    if (!out_path.empty()) {
      std::filesystem::remove(out_path + ".tmp", ec);
    }
    return kExitBadFile;
  }
  return 0;
}
