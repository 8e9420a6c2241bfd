// PointerTable and AddressSpace: resolution of addresses inside allocations, bounds, misuse.
#include <catch2/catch.hpp>

#include "address_space.h"
#include "pointer_table.h"

using gc2cl::AddressSpace;
using gc2cl::Allocation;
using gc2cl::PointerTable;
using gc2cl::RangeStatus;

namespace {
gc2cl::BufferHandle handle(int i) { return reinterpret_cast<gc2cl::BufferHandle>(static_cast<uintptr_t>(i)); }
}  // namespace

TEST_CASE("pointer table resolves any address inside an allocation", "[pointer_table]") {
  PointerTable t;
  REQUIRE(t.insert(0x1000, 0x100, handle(1)));
  REQUIRE(t.insert(0x2000, 0x10, handle(2)));
  struct Case {
    uintptr_t address;
    const void* buffer;  // nullptr: not found
    size_t offset;
  } cases[] = {
      {0x1000, handle(1), 0},   {0x1001, handle(1), 1},  {0x10ff, handle(1), 0xff},
      {0x1100, nullptr, 0},     {0x0fff, nullptr, 0},    {0x2000, handle(2), 0},
      {0x200f, handle(2), 0xf}, {0x2010, nullptr, 0},    {0x0, nullptr, 0},
  };
  for (const Case& c : cases) {
    INFO("address " << std::hex << c.address);
    const Allocation* a = t.find(c.address);
    if (!c.buffer) {
      CHECK(a == nullptr);
    } else {
      REQUIRE(a != nullptr);
      CHECK(a->buffer == c.buffer);
      CHECK(c.address - a->base == c.offset);
    }
  }
  CHECK(t.size() == 2);
  CHECK(t.bytes_in_use() == 0x110);
}

TEST_CASE("pointer table range checks", "[pointer_table]") {
  PointerTable t;
  REQUIRE(t.insert(0x1000, 0x100, handle(1)));
  const Allocation* a = nullptr;
  size_t off = 0;
  CHECK(t.find_range(0x1000, 0x100, &a, &off) == RangeStatus::ok);
  CHECK(t.find_range(0x1080, 0x80, &a, &off) == RangeStatus::ok);
  CHECK(off == 0x80);
  CHECK(t.find_range(0x1080, 0x81, &a, &off) == RangeStatus::out_of_range);
  CHECK(t.find_range(0x1000, SIZE_MAX, &a, &off) == RangeStatus::out_of_range);
  CHECK(t.find_range(0x10ff, 0, &a, &off) == RangeStatus::ok);
  CHECK(t.find_range(0x1100, 1, &a, &off) == RangeStatus::unknown_address);
  CHECK(t.find_range(0x500, 1, &a, &off) == RangeStatus::unknown_address);
}

TEST_CASE("pointer table rejects overlaps, erases by base only", "[pointer_table]") {
  PointerTable t;
  REQUIRE(t.insert(0x1000, 0x100, handle(1)));
  CHECK_FALSE(t.insert(0x1000, 0x10, handle(2)));
  CHECK_FALSE(t.insert(0x10ff, 0x10, handle(2)));
  CHECK_FALSE(t.insert(0xf00, 0x101, handle(2)));
  CHECK_FALSE(t.insert(0, 0x10, handle(2)));
  CHECK(t.insert(0xf00, 0x100, handle(3)));
  CHECK(t.insert(0x1100, 0, handle(4)));  // 0-byte allocation: only its base resolves
  CHECK(t.find(0x1100)->buffer == handle(4));
  CHECK(t.find(0x1101) == nullptr);
  Allocation removed;
  CHECK_FALSE(t.erase(0x1001, &removed));  // inside, not the base
  CHECK(t.erase(0x1000, &removed));
  CHECK(removed.buffer == handle(1));
  CHECK_FALSE(t.erase(0x1000, &removed));  // double free
  CHECK(t.find(0x1000) == nullptr);
  CHECK(t.find(0xf80)->buffer == handle(3));
  t.clear();
  CHECK(t.size() == 0);
  CHECK(t.find(0xf80) == nullptr);
}

TEST_CASE("address space hands out aligned, fresh, separated addresses", "[address_space]") {
  AddressSpace space(size_t(1) << 26);
  REQUIRE(space.ok());
  const uintptr_t a = space.take(100);
  const uintptr_t b = space.take(0);
  const uintptr_t c = space.take(256);
  REQUIRE(a != 0);
  CHECK(a % AddressSpace::k_alignment == 0);
  CHECK(b % AddressSpace::k_alignment == 0);
  CHECK(b > a + 100);  // a gap after each allocation: a + size never names the next one
  CHECK(c > b);
  CHECK(space.contains(a));
  CHECK(space.contains(c + 255));
  CHECK_FALSE(space.contains(reinterpret_cast<uintptr_t>(&space)));
  CHECK(space.take(size_t(1) << 30) == 0);  // more than reserved
  CHECK(space.take(SIZE_MAX) == 0);
}
