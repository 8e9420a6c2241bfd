// BuildOnce: one build however many threads ask, and a build that throws is tried again.
#include <catch2/catch.hpp>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "rules/build_once.h"

using gc2cl::BuildOnce;

TEST_CASE("BuildOnce builds once for all threads, and they all see what it built", "[rules][lazy]") {
  for (int round = 0; round < 50; ++round) {
    BuildOnce once;
    std::atomic<int> builds{0};
    int value = 0;  // written inside the build only
    std::vector<int> seen(8, -1);
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < seen.size(); ++t) {
      threads.emplace_back([&, t] {
        once.run([&] {
          builds.fetch_add(1);
          value = 42;
        });
        seen[t] = value;
      });
    }
    for (std::thread& th : threads) th.join();
    CHECK(builds.load() == 1);
    for (int v : seen) CHECK(v == 42);
  }
}

TEST_CASE("BuildOnce: a build that throws leaves it unbuilt for the next caller", "[rules][lazy]") {
  BuildOnce once;
  int builds = 0;
  CHECK_THROWS_AS(once.run([&] {
                    ++builds;
                    throw std::runtime_error("no");
                  }),
                  std::runtime_error);
  once.run([&] { ++builds; });
  once.run([&] { ++builds; });
  CHECK(builds == 2);
}
