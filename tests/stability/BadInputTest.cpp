// The committed bad-input corpus (tests/data/bad): each row of expected.tsv runs the tessera
// command on one bad file and must exit with the given status and print the error line with our
// code and our words; a '*' in the row stands for a library's words, which are not compared.
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <sys/wait.h>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/Scratch.h"

namespace {

struct Row {
    int status;
    std::string code, args, words;
};

std::vector<Row> rows() {
    std::ifstream in(TESSERA_BAD_INPUT "/expected.tsv");
    std::vector<Row> out;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> f(1);
        for (char c : line) {
            if (c == '\t') f.emplace_back();
            else f.back() += c;
        }
        if (f.size() != 4) {
            ADD_FAILURE() << "malformed row (want 4 tab-separated fields): " << line;
            continue;
        }
        out.push_back({std::stoi(f[0]), f[1], f[2], f[3]});
    }
    return out;
}

// Whole-line match where '*' matches any run of characters (and nothing else is special: the
// rows hold brackets and quotes of their own).
bool matches(std::string_view text, std::string_view pattern) {
    if (pattern.empty()) return text.empty();
    if (pattern[0] == '*') {
        for (std::size_t skip = 0; skip <= text.size(); ++skip)
            if (matches(text.substr(skip), pattern.substr(1))) return true;
        return false;
    }
    return !text.empty() && text[0] == pattern[0] && matches(text.substr(1), pattern.substr(1));
}

TEST(BadInputTest, TheMatcherComparesWholeLinesWithWildcards) {
    EXPECT_TRUE(matches("a [X]: b: lib says", "a [X]: b: *"));
    EXPECT_TRUE(matches("x --scene y --size z", "*--scene*--size*"));
    EXPECT_FALSE(matches("a [X]: b: lib says", "a [X]: b"));
    EXPECT_FALSE(matches("a [Y]: b: c", "a [X]: b: *"));
    EXPECT_FALSE(matches("prefix a", "a"));
}

TEST(BadInputTest, EveryCorpusFileIsRefusedWithItsCodeAndOurWords) {
    const auto all = rows();
    ASSERT_GE(all.size(), 30u) << "expected.tsv is missing or short";
    const std::string out = (tessera::test::scratchDir() / "out").string();
    for (const Row& row : all) {
        // stderr only; stdout (progress, "wrote") is dropped.
        const std::string cmd = "cd " TESSERA_BAD_INPUT " && " TESSERA_BINARY " " + row.args + " --out '" + out + "' 2>&1 >/dev/null";
        FILE* pipe = popen(cmd.c_str(), "r");
        ASSERT_NE(pipe, nullptr);
        std::string err;
        std::array<char, 4096> buffer;
        while (std::fgets(buffer.data(), buffer.size(), pipe)) err += buffer.data();
        const int status = pclose(pipe);
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == row.status)
            << row.args << ": exit " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1) << ", expected " << row.status;
        const std::string pattern = "tessera: error [" + row.code + "]: " + row.words;
        std::istringstream lines(err);
        bool found = false;
        for (std::string l; std::getline(lines, l);) found = found || matches(l, pattern);
        EXPECT_TRUE(found) << row.args << "\n  expected: " << pattern << "\n  printed:\n" << err;
    }
}

}  // namespace
