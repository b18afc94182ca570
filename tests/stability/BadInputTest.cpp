// The committed bad-input corpus (tests/data/bad): each row of expected.tsv runs the tessera
// command on one bad file and must exit with the given status and print the given line exactly.
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

#include <gtest/gtest.h>

namespace {

struct Row {
    int status;
    std::string args, line;
};

std::vector<Row> rows() {
    std::ifstream in(TESSERA_BAD_INPUT "/expected.tsv");
    std::vector<Row> out;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        const auto a = line.find('\t'), b = line.find('\t', a + 1);
        if (a == std::string::npos || b == std::string::npos) {
            ADD_FAILURE() << "malformed row: " << line;
            continue;
        }
        out.push_back({std::stoi(line.substr(0, a)), line.substr(a + 1, b - a - 1), line.substr(b + 1)});
    }
    return out;
}

TEST(BadInputTest, EveryCorpusFileIsRefusedWithItsExactError) {
    const auto all = rows();
    ASSERT_GE(all.size(), 30u) << "expected.tsv is missing or short";
    for (const Row& row : all) {
        // stderr only; stdout (progress, "wrote") is dropped.
        const std::string cmd = "cd " TESSERA_BAD_INPUT " && " TESSERA_BINARY " " + row.args + " --out /tmp/tessera-bad-input 2>&1 >/dev/null";
        FILE* pipe = popen(cmd.c_str(), "r");
        ASSERT_NE(pipe, nullptr);
        std::string err;
        std::array<char, 4096> buffer;
        while (std::fgets(buffer.data(), buffer.size(), pipe)) err += buffer.data();
        const int status = pclose(pipe);
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == row.status)
            << row.args << ": exit " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1) << ", expected " << row.status;
        std::istringstream lines(err);
        bool found = false;
        for (std::string l; std::getline(lines, l);) found = found || l == row.line;
        EXPECT_TRUE(found) << row.args << "\n  expected: " << row.line << "\n  printed:\n" << err;
    }
}

}  // namespace
