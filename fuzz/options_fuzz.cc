// libFuzzer target: option values for one registered problem or algorithm (the first byte
// chooses it), given as "k=v,..." text (as on the command line) or as a JSON object (as in a
// spec), the second byte says which. Algorithms are also created, as a trial would.
#include <cstddef>
#include <cstdint>
#include <string>

#include "trajbench/core/error.h"
#include "trajbench/core/json.h"
#include "trajbench/core/options.h"
#include "trajbench/harness/registries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const auto& registries = trajbench::Registries::Builtin();
  const auto& problems = registries.problems.entries();
  const auto& algorithms = registries.algorithms.entries();
  const std::size_t pick = data[0] % (problems.size() + algorithms.size());
  const bool as_json = data[1] & 1;
  const std::string text(reinterpret_cast<const char*>(data + 2), size - 2);
  try {
    const nlohmann::json values =
        as_json ? trajbench::ParseJson(text, "options") : trajbench::ParseOptionText(text);
    if (pick < problems.size()) {
      (void)problems[pick].resolve_options(values);
    } else {
      (void)algorithms[pick - problems.size()].create(values, nullptr);
    }
  } catch (const trajbench::InputError&) {
  }
  return 0;
}
