// libFuzzer target: the map loader. Any text must either parse into a valid map or be refused
// with a MapError; any other exception, a crash or a sanitizer report is a finding. An accepted
// map must survive a round trip through mapToYaml.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "world/map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  fb::Map map;
  try {
    map = fb::parseMap(text, "fuzz");
  } catch (const fb::MapError&) {
    return 0;
  }
  const fb::Map again = fb::parseMap(fb::mapToYaml(map), "round-trip");
  if (again.obstacles.size() != map.obstacles.size() || again.gates.size() != map.gates.size()) std::abort();
  return 0;
}
