// Catch2 runner for unifsi.  A listener counts test cases and prints
// "N passed, N failed" as the last line, the summary CI reads.
#define CATCH_CONFIG_RUNNER
#include "catch.hpp"
#include <cstdio>

namespace {
int passed = 0, failed = 0;

#ifdef UNIFSI_CATCH3
using EventListenerBase = Catch::EventListenerBase;
#else
using EventListenerBase = Catch::TestEventListenerBase;  // declared with CATCH_CONFIG_RUNNER
#endif

struct CountingListener : EventListenerBase {
    using EventListenerBase::EventListenerBase;
    void testCaseEnded(Catch::TestCaseStats const& s) override {
        (s.totals.assertions.failed > 0 ? failed : passed) += 1;
    }
};
}  // namespace
CATCH_REGISTER_LISTENER(CountingListener)

int main(int argc, char* argv[]) {
    int rc = Catch::Session().run(argc, argv);
    std::printf("%d passed, %d failed\n", passed, failed);
    return rc != 0 || failed > 0 ? 1 : 0;
}
