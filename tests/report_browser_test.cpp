// A report from a short real run, opened in headless Chromium (Debian's chromium, which scripts/deps
// installs): the page loads with no console error, references nothing outside itself, and its screenshot is
// not blank. The test skips only when /usr/bin/chromium is absent.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include "chromium_support.hpp"

namespace fs = std::filesystem;

namespace {

using autotelic::testing_support::console_errors;
using autotelic::testing_support::kChromium;
constexpr int kWidthPx = 1200, kHeightPx = 3000;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

fs::path work_dir() {
  static const fs::path d = [] {
    const fs::path p = fs::path(testing::TempDir()) / ("report-browser-" + std::to_string(getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return d;
}

// Runs headless Chromium on `page` with `args`; stdout to `out`, stderr (its log) to `log`. Returns the exit
// code.
int chromium(const fs::path& page, const std::string& args, const fs::path& out, const fs::path& log) {
  return autotelic::testing_support::run_chromium("file://" + fs::absolute(page).string(), args,
                                                  work_dir() / ("profile-" + out.filename().string()), out,
                                                  log);
}

// Every src= or href= that is not a data: URI or a link within the page, and every url() that is not #local.
std::string outside_references(const std::string& html) {
  std::string found;
  for (const char* attr : {"src=\"", "href=\"", "src='", "href='"}) {
    for (std::size_t at = html.find(attr); at != std::string::npos; at = html.find(attr, at + 1)) {
      const std::string v = html.substr(at + std::string(attr).size(), 80);
      if (v.rfind("data:", 0) != 0 && v.rfind("#", 0) != 0) found += v + "\n";
    }
  }
  for (std::size_t at = html.find("url("); at != std::string::npos; at = html.find("url(", at + 1)) {
    if (html.compare(at, 5, "url(#") != 0) found += html.substr(at, 60) + "\n";
  }
  return found;
}

class ReportInChromium : public testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kChromium)) GTEST_SKIP() << kChromium << " is missing (scripts/deps installs it)";
  }
};

// The checks above must be able to fail: a page with a script error and an outside image trips both.
TEST_F(ReportInChromium, ChecksCatchAConsoleErrorAndAnOutsideImage) {
  const fs::path bad = work_dir() / "bad.html";
  std::ofstream(bad)
      << "<!DOCTYPE html><html><body><img src=\"missing.png\"><script>no_such_function();</script>"
         "</body></html>\n";
  ASSERT_EQ(chromium(bad, "--enable-logging=stderr --v=0 --dump-dom", work_dir() / "bad.dom",
                     work_dir() / "bad.log"),
            0);
  EXPECT_NE(console_errors(slurp(work_dir() / "bad.log")), "");
  EXPECT_NE(outside_references(slurp(bad)), "");
}

TEST_F(ReportInChromium, ReportOfAShortRunLoadsCleanAndIsNotBlank) {
  const fs::path runs = work_dir() / "runs";
  const std::string bin = AUTOTELIC_BIN, data = AUTOTELIC_TEST_DATA;
  ASSERT_EQ(std::system((bin + " run " + data + "/tiny_learner.toml --seeds 1-2 --trials 8 --out " +
                         (runs / "learner").string() + " 2>/dev/null")
                            .c_str()),
            0);
  ASSERT_EQ(std::system((bin + " run " + data + "/tiny_handcoded.toml --out " + (runs / "hand").string() +
                         " 2>/dev/null")
                            .c_str()),
            0);
  const fs::path page = work_dir() / "report.html";
  ASSERT_EQ(std::system((bin + " report " + (runs / "learner").string() + " " + (runs / "hand").string() +
                         " --out " + page.string() + " 2>/dev/null")
                            .c_str()),
            0);
  const std::string html = slurp(page);
  EXPECT_EQ(outside_references(html), "");

  ASSERT_EQ(chromium(page, "--enable-logging=stderr --v=0 --dump-dom", work_dir() / "dom.html",
                     work_dir() / "dom.log"),
            0);
  EXPECT_EQ(console_errors(slurp(work_dir() / "dom.log")), "");
  const std::string dom = slurp(work_dir() / "dom.html");
  for (const char* id : {"fig3-g1", "fig7-tss-g1", "fig2-g1", "overview-score"}) {
    EXPECT_TRUE(contains(dom, std::string("id=\"") + id + "\"")) << id;
  }

  const fs::path shot = work_dir() / "shot.png";
  ASSERT_EQ(chromium(page,
                     "--screenshot=" + shot.string() + " --window-size=" + std::to_string(kWidthPx) + "," +
                         std::to_string(kHeightPx),
                     work_dir() / "shot.out", work_dir() / "shot.log"),
            0);
  int w = 0, h = 0, channels = 0;
  unsigned char* px = stbi_load(shot.c_str(), &w, &h, &channels, 3);
  ASSERT_NE(px, nullptr) << stbi_failure_reason();
  EXPECT_EQ(w, kWidthPx);
  EXPECT_EQ(h, kHeightPx);
  long long non_white = 0, blue = 0;
  double sum = 0.0, sum_sq = 0.0;
  const long long n = static_cast<long long>(w) * h;
  for (long long i = 0; i < n; ++i) {
    const int r = px[3 * i], g = px[3 * i + 1], b = px[3 * i + 2];
    const double lum = (r + g + b) / 3.0;
    sum += lum;
    sum_sq += lum * lum;
    non_white += lum < 245.0;
    blue += b > r + 60 && b > g + 30;  // the median lines and seed lines are blue
  }
  stbi_image_free(px);
  const double mean = sum / n, sd = std::sqrt(std::max(0.0, sum_sq / n - mean * mean));
  constexpr double kMinInkFraction = 0.03, kMinSd = 20.0, kMinBluePx = 2000;
  EXPECT_GT(static_cast<double>(non_white) / n, kMinInkFraction);
  EXPECT_GT(sd, kMinSd);
  EXPECT_GT(blue, kMinBluePx);
}

}  // namespace
