#pragma once
// Counts heap allocations made by this process between start() and stop(), at the malloc level
// (Debian's libCppUTest.a already defines operator new/delete for its leak detector, and every
// operator new ends in malloc anyway). Plain builds replace malloc & co. and forward to glibc's
// __libc_* entry points; AddressSanitizer builds, where ASan owns malloc, use its allocation hooks.

namespace divepilot::test::allocation_counter {

void start() noexcept;
/// Allocations (malloc, calloc, realloc, memalign, posix_memalign, aligned_alloc) since start().
long stop() noexcept;
/// Which mechanism counted: "glibc-forwarding" or "asan-hooks".
const char* mechanism() noexcept;

}  // namespace divepilot::test::allocation_counter
