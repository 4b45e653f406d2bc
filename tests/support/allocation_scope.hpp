#pragma once
// Counts every allocation made through CppUTest's allocators (operator new, new[] and the
// cpputest malloc) while an AllocationScope is alive. Debian's libCppUTest defines the global
// operator new itself and routes it through these allocators, so this sees every `new` of the
// code under test; tests/unit/alloc counts at the glibc malloc level instead.
#include <cstddef>

#include <CppUTest/TestHarness.h>
#include <CppUTest/TestMemoryAllocator.h>

namespace divepilot::test {

class AllocationScope {
 public:
  AllocationScope()
      : new_(accountant_, getCurrentNewAllocator()),
        array_(accountant_, getCurrentNewArrayAllocator()),
        malloc_(accountant_, getCurrentMallocAllocator()),
        previous_new_(getCurrentNewAllocator()),
        previous_array_(getCurrentNewArrayAllocator()),
        previous_malloc_(getCurrentMallocAllocator()) {
    setCurrentNewAllocator(&new_);
    setCurrentNewArrayAllocator(&array_);
    setCurrentMallocAllocator(&malloc_);
  }
  AllocationScope(const AllocationScope&) = delete;
  AllocationScope& operator=(const AllocationScope&) = delete;
  ~AllocationScope() { stop(); }

  /// Puts the previous allocators back; count() stays readable.
  void stop() {
    if (stopped_) return;
    setCurrentNewAllocator(previous_new_);
    setCurrentNewArrayAllocator(previous_array_);
    setCurrentMallocAllocator(previous_malloc_);
    stopped_ = true;
  }

  [[nodiscard]] std::size_t count() const { return accountant_.totalAllocations(); }

 private:
  MemoryAccountant accountant_;
  AccountingTestMemoryAllocator new_;
  AccountingTestMemoryAllocator array_;
  AccountingTestMemoryAllocator malloc_;
  TestMemoryAllocator* previous_new_;
  TestMemoryAllocator* previous_array_;
  TestMemoryAllocator* previous_malloc_;
  bool stopped_{false};
};

}  // namespace divepilot::test
