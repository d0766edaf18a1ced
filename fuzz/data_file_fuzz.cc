// A corridor data file and its provenance sidecar (corridors/data_file.h). The input is the CSV,
// a line "----", then the sidecar's YAML; the seeds are the shipped data files with theirs.
#include <fstream>
#include <iterator>

#include "corridors/data_file.h"
#include "fuzz/harness.h"

namespace {
constexpr std::string_view kSeparator = "\n----\n";

std::string FileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::optional<std::string> DataFileSeed(const std::filesystem::path& file) {
  if (file.extension() != ".csv") return std::nullopt;
  std::filesystem::path sidecar = file;
  sidecar += ".provenance.yaml";
  std::string input = FileText(file);
  if (std::filesystem::exists(sidecar)) input += std::string(kSeparator) + FileText(sidecar);
  return input;
}
const biofid::fuzz::RegisterSeedMaker kSeeds("data_file", DataFileSeed);
}  // namespace

BIOFID_FUZZ_HARNESS(data_file) {
  using namespace biofid;
  const size_t cut = text.find(kSeparator);
  const std::string_view csv = text.substr(0, cut);
  const std::string_view sidecar =
      cut == std::string_view::npos ? "" : text.substr(cut + kSeparator.size());
  const auto path = fuzz::ScratchFile("data.csv", csv);
  const auto sidecar_path = fuzz::ScratchFile("data.csv.provenance.yaml", sidecar);
  if (cut == std::string_view::npos) std::filesystem::remove(sidecar_path);  // none given
  const corridors::DataFile data = corridors::LoadDataFile(path);
  for (const auto& name : data.CurveNames()) data.ReadCurveAsStored(name);
}
