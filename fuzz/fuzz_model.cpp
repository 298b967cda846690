// libFuzzer target: the model-file loader. Any bytes must either load into a checked network or
// be refused with a ModelError whose message is one line; anything else is a finding.
// The checksum line would stop nearly every mutation at the first check, so inputs whose first
// byte is odd are taken as the file after its checksum line (header length line, header,
// weights) and get a correct checksum line put in front: the mutations then reach the header
// fields, the action table, the weights archive and the self-check.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "learning/model_file.hpp"
#include "learning/runtime.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fb::configureTorchRuntime();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] & 1) {
    const size_t nl = bytes.find('\n');
    const std::string body = nl == std::string::npos ? "" : bytes.substr(nl + 1);
    bytes = std::string(fb::kModelFormat) + "\n" + bytes.substr(0, nl == std::string::npos ? bytes.size() : nl) +
            "\nfnv1a64:" + fb::fnv1a64(body) + "\n" + body;
  }
  try {
    fb::loadModelFromBytes(bytes, "fuzz");
  } catch (const fb::ModelError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) std::abort();
  }
  return 0;
}
