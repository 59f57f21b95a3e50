// libFuzzer target: a spec file's text through ParseJson, SpecFromJson and Resolve (every option
// checked by the registries), then the spec's own JSON back. Bad input must end in InputError;
// anything else (another exception, a crash, a sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "trajbench/core/error.h"
#include "trajbench/core/json.h"
#include "trajbench/harness/registries.h"
#include "trajbench/harness/spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    trajbench::ExperimentSpec spec =
        trajbench::SpecFromJson(trajbench::ParseJson(text, "spec.json"), "spec.json");
    spec.Resolve(trajbench::Registries::Builtin());
    (void)trajbench::SpecHash(spec);
  } catch (const trajbench::InputError&) {
  }
  return 0;
}
