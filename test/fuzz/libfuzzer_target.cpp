// libFuzzer's entry point for the decoding path of every receiver (decode_target.hpp). Built only
// when the compiler is clang (-fsanitize=fuzzer,address,undefined; test/fuzz/CMakeLists.txt);
// its seed corpus is what `fuzz_decode --write-seeds DIR` writes. A broken property aborts, which
// libFuzzer reports with the input that did it.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "decode_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static concord::fuzz::DecodeTarget target;
  const concord::fuzz::Outcome outcome = target.feed(data, size, false);
  if (outcome.failure) {
    std::fprintf(stderr, "decode target: %s\n", outcome.failure->c_str());
    std::abort();
  }
  return 0;
}
