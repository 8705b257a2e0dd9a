// The allocation cap behind lcmutil::decode (decode.hpp). The code lcm-gen 1.3.1 generates resizes
// an array to its decoded count, then reads it with __T_decode_array (lcm_coretypes.h), whose
// bounds check computes sizeof(T) * count in an int: a corrupt count of 2^31 / sizeof(T) or more
// overflows it and the decode reads far past the message (a crash on one bad datagram). Such a
// count always asks the resize for 2 GiB or more first. So while a message is decoded, single
// allocations above a cap well below that fail with std::bad_alloc, which decode() reports as a
// corrupt message. Outside decoding this operator new behaves as the default one. It lives in this
// object file together with DecodeAllocationCap, so every program that decodes links it.
//
// The cap is 1 MiB plus 64 bytes per message byte: no valid concord message needs more (an array
// entry takes at most 32 bytes of memory, a std::string, and at least one byte of the message;
// rows that may be empty, e.g. contact[num_stages][num_feet], have the count of an earlier array
// whose rows take 24 bytes or more), and a small corrupt message cannot make its receiver clear
// much memory. With 64 MiB for any message (before test/fuzz), a 170-byte admm_iterate_t with
// num_stages corrupted to 2.7 million cost its receiver 2.5 ms of allocating and clearing (a
// hostile bus sends 500 such messages a second).
#include <atomic>
#include <cstdlib>
#include <new>

#include "concord/lcm/decode.hpp"

namespace {
thread_local std::size_t t_decode_allocation_cap = 0;  // bytes; 0: no cap
std::atomic<std::uint64_t> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (t_decode_allocation_cap != 0 && size > t_decode_allocation_cap) throw std::bad_alloc();
  if (size == 0) size = 1;
  for (;;) {
    if (void* p = std::malloc(size)) return p;
    std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

// The rest of the family, so that every allocation of these is malloc() and every free free():
// the default ones may not be, e.g. under AddressSanitizer, which pairs its own new and delete.
// With only the plain new and deletes replaced, ASan's nothrow new (libstdc++'s
// std::get_temporary_buffer for std::stable_sort, libFuzzer reading its corpus) met this delete:
// an alloc-dealloc mismatch (test/fuzz's libFuzzer run found it).
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return ::operator new(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return ::operator new(size, tag);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace concord::lcmutil {

DecodeAllocationCap::DecodeAllocationCap(int message_bytes) {
  const std::size_t bytes = message_bytes > 0 ? static_cast<std::size_t>(message_bytes) : 0;
  t_decode_allocation_cap =
      std::min<std::size_t>(std::size_t{1} << 30, (std::size_t{1} << 20) + 64 * bytes);
}

DecodeAllocationCap::~DecodeAllocationCap() { t_decode_allocation_cap = 0; }

std::uint64_t allocation_count() { return g_allocations.load(std::memory_order_relaxed); }

}  // namespace concord::lcmutil
