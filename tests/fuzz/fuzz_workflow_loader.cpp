// libFuzzer target on the workflow loader: any bytes as a workflow file, next
// to copies of the shipped workflows (so `extends:` reaches real bases), with
// the plugins of the build. A bad file must end in InputError (exit 2 of
// `bedload check`); any other exception, a crash, a sanitizer report or a
// hang is a finding.
#include <dlfcn.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "bedload/core/diagnostics.hpp"
#include "bedload/core/registry.hpp"
#include "bedload/workflow/workflow.hpp"

namespace {

// A folder of this process with the shipped workflows (BEDLOAD_FUZZ_WORKFLOWS) copied in.
const std::filesystem::path& workFolder() {
  static const std::filesystem::path folder = [] {
    const auto path = std::filesystem::temp_directory_path() / ("bedload_fuzz_" + std::to_string(getpid()));
    std::filesystem::create_directories(path);
    if (const char* shipped = std::getenv("BEDLOAD_FUZZ_WORKFLOWS"))
      for (const auto& entry : std::filesystem::directory_iterator(shipped))
        if (entry.path().extension() == ".yaml")
          std::filesystem::copy_file(entry.path(), path / entry.path().filename(),
                                     std::filesystem::copy_options::overwrite_existing);
    return path;
  }();
  return folder;
}

// The loader opens and closes plugin libraries for each workflow; libFuzzer keeps
// pointers to their coverage counters, so they must never be unmapped.
void pinPluginLibraries() {
  const auto folder = std::filesystem::read_symlink("/proc/self/exe").parent_path() / "../lib/bedload/plugins";
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".so") dlopen(entry.path().c_str(), RTLD_NOW | RTLD_NODELETE);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  pinPluginLibraries();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = workFolder() / "input.yaml";
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                 static_cast<std::streamsize>(size));
  bedload::Registry registry;
  bedload::registerBuiltinTypes(registry);
  try {
    bedload::loadWorkflow(file, {}, registry);
  } catch (const bedload::InputError&) {
    // the expected end of a bad workflow
  }
  return 0;
}
