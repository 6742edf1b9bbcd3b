// core/ must not include GL, Vulkan or window-system headers: the Frame is API-neutral.
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <gtest/gtest.h>

TEST(CoreHeaders, NoGraphicsApiIncludes) {
    const std::filesystem::path core = std::filesystem::path(LOCKSTEP_SOURCE_DIR) / "core";
    ASSERT_TRUE(std::filesystem::is_directory(core)) << core;
    const std::regex banned(R"(^\s*#\s*include\s*[<"](GL/|GLFW/|vulkan/|EGL/|GLES|KHR/|X11/|wayland))");
    int files = 0;
    for (const auto& e : std::filesystem::recursive_directory_iterator(core)) {
        if (!e.is_regular_file()) continue;
        const auto ext = e.path().extension();
        if (ext != ".h" && ext != ".cpp") continue;
        files++;
        std::ifstream in(e.path());
        std::string line;
        int n = 0;
        while (std::getline(in, line)) {
            n++;
            EXPECT_FALSE(std::regex_search(line, banned)) << e.path().string() << ":" << n << ": " << line;
        }
    }
    EXPECT_GT(files, 5) << "expected core sources under " << core;
}
