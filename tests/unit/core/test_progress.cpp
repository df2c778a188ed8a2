#include "common/log/progress.hpp"

#include "tests/support/test_paths.hpp"

#include <fcntl.h>
#include <pty.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace cartwheel;

TEST(Progress, SilentWhenNotATerminal) {
    const auto path = test::scratch_dir("progress") / "log.txt";
    std::FILE* file = std::fopen(path.c_str(), "w");
    ASSERT_NE(file, nullptr);
    {
        Progress progress("meshing", 100, file);
        EXPECT_FALSE(progress.shown());
        for (int i = 0; i < 100; ++i) progress.advance();
    }
    std::fclose(file);
    EXPECT_EQ(std::filesystem::file_size(path), 0u); // logs and CI output stay clean
}

TEST(Progress, DrawsOnATerminalFromManyThreads) {
    int master = -1, slave = -1;
    ASSERT_EQ(openpty(&master, &slave, nullptr, nullptr, nullptr), 0);
    std::FILE* terminal = fdopen(slave, "w");
    ASSERT_NE(terminal, nullptr);
    {
        Progress progress("steps", 40, terminal);
        EXPECT_TRUE(progress.shown());
        std::thread a([&] {
            for (int i = 0; i < 20; ++i) progress.advance();
        });
        std::thread b([&] {
            for (int i = 0; i < 20; ++i) progress.advance();
        });
        a.join();
        b.join();
    }
    std::fflush(terminal);
    // Read what the terminal received: the final count is always drawn.
    fcntl(master, F_SETFL, O_NONBLOCK);
    std::string seen;
    char buffer[4096];
    for (ssize_t n; (n = ::read(master, buffer, sizeof buffer)) > 0;) seen.append(buffer, n);
    std::fclose(terminal);
    ::close(master);
    EXPECT_THAT(seen, ::testing::HasSubstr("steps 40/40  100.0%"));
}
