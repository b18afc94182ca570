// Scratch directories per test case and process.
#include "tests/support/Scratch.h"

#include <cstdio>
#include <optional>
#include <string>
#include <system_error>

#include <unistd.h>

#include <gtest/gtest.h>

namespace tessera::test {
namespace {

namespace fs = std::filesystem;

// "Suite/Param.Case/0" -> "Suite-Param.Case-0": one path component.
std::string fullTestName() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "no-test";
    for (char& c : name)
        if (c == '/' || c == ' ') c = '-';
    return name;
}

std::optional<fs::path> gDir;

class ScratchListener : public ::testing::EmptyTestEventListener {
    void OnTestEnd(const ::testing::TestInfo& info) override {
        if (!gDir) return;
        std::error_code ec;  // never throw here: a failure to clean up must not hide the result
        if (info.result()->Failed()) std::printf("scratch directory kept: %s\n", gDir->c_str());
        else fs::remove_all(*gDir, ec);
        gDir.reset();
    }
};

}  // namespace

const fs::path& scratchDir() {
    if (!gDir) {
        gDir = fs::path(TESSERA_TEST_SCRATCH) / (fullTestName() + "-" + std::to_string(getpid()));
        std::error_code ec;
        fs::remove_all(*gDir, ec);  // a directory left by an earlier process of the same pid
        fs::create_directories(*gDir, ec);
        EXPECT_FALSE(ec) << "cannot create the scratch directory " << *gDir << ": " << ec.message();
    }
    return *gDir;
}

fs::path artefact(std::string_view what) { return scratchDir() / (fullTestName() + "." + std::string(what)); }

void installScratchListener() {
    ::testing::UnitTest::GetInstance()->listeners().Append(new ScratchListener);
}

}  // namespace tessera::test
