// The served page in headless Chromium (Debian's chromium, which scripts/deps installs), as a person would
// open it: a finished seeds folder's page draws one curve per seed with as many points as its trials.csv has
// rows; a live page's camera image (its pixels) differs between two moments of a run; and the page loads and
// draws with every network cut off but localhost. Skips only when /usr/bin/chromium is absent.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include "chromium_support.hpp"
#include "serve_support.hpp"

namespace fs = std::filesystem;
namespace ts = autotelic::testing_support;

namespace {

// Virtual time Chromium gives the page's polls before it dumps the DOM, ms: a folder's page, a live one.
constexpr int kPageTimeMs = 2500, kLivePageTimeMs = 1200;
// Every name resolves to nothing and every request goes to a dead proxy, but loopback's.
constexpr const char* kNetworkCut =
    "--proxy-server=http://127.0.0.1:9 --host-resolver-rules='MAP * ~NOTFOUND , EXCLUDE 127.0.0.1'";

fs::path work_dir() {
  static const fs::path d = ts::fresh_dir("serve-browser");
  return d;
}

// The page at `url` after kPageTimeMs of its time, as Chromium's DOM; its log into `name`.log.
std::string page_dom(const std::string& url, const std::string& name, const std::string& more = "",
                     int time_ms = kPageTimeMs) {
  const fs::path out = work_dir() / (name + ".html"), log = work_dir() / (name + ".log");
  EXPECT_EQ(ts::run_chromium(url,
                             "--enable-logging=stderr --v=0 --virtual-time-budget=" +
                                 std::to_string(time_ms) + " " + more + " --dump-dom",
                             work_dir() / ("profile-" + name), out, log),
            0);
  EXPECT_EQ(ts::console_errors(ts::slurp(log)), "") << name;
  return ts::slurp(out);
}

// The element of `dom` with id `id`, from its tag to its closing tag `tag`.
std::string element(const std::string& dom, const std::string& id, const std::string& tag) {
  const std::size_t at = dom.find("id=\"" + id + "\"");
  if (at == std::string::npos) return "";
  const std::size_t start = dom.rfind("<" + tag, at), end = dom.find("</" + tag + ">", at);
  return end == std::string::npos ? "" : dom.substr(start, end - start);
}

// Per run id, the number of points of its curve in the chart `chart` (an SVG element's text).
std::map<std::string, int> curve_points(const std::string& chart) {
  std::map<std::string, int> out;
  const std::regex line("<polyline class=\"run\"[^>]*data-run=\"([^\"]*)\"[^>]*points=\"([^\"]*)\"");
  for (auto m = std::sregex_iterator(chart.begin(), chart.end(), line); m != std::sregex_iterator(); ++m) {
    const std::string points = (*m)[2];
    out[(*m)[1]] = points.empty() ? 0 : static_cast<int>(std::count(points.begin(), points.end(), ' ')) + 1;
  }
  return out;
}

std::string base64_decode(const std::string& text) {
  std::string out;
  int bits = 0, value = 0;
  for (const char c : text) {
    const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* at = std::strchr(table, c);
    if (c == '=' || at == nullptr || c == '\0') break;
    value = value << 6 | static_cast<int>(at - table);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((value >> bits) & 0xff);
    }
  }
  return out;
}

// The pixels of the camera image the page drew (its "save the camera image" link: the canvas as a PNG).
std::vector<unsigned char> camera_pixels(const std::string& dom, int& w, int& h) {
  const std::string prefix = "data:image/png;base64,";
  const std::size_t at = dom.find(prefix, dom.find("id=\"camera-png\"") - 200);
  if (at == std::string::npos) return {};
  const std::string png =
      base64_decode(dom.substr(at + prefix.size(), dom.find('"', at) - at - prefix.size()));
  int channels = 0;
  unsigned char* px = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()),
                                            static_cast<int>(png.size()), &w, &h, &channels, 1);
  if (px == nullptr) return {};
  std::vector<unsigned char> out(px, px + static_cast<std::size_t>(w) * h);
  stbi_image_free(px);
  return out;
}

int trials_rows(const fs::path& csv) {
  const std::string text = ts::slurp(csv);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n')) - 1;
}

class ServedPageInChromium : public testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(ts::kChromium)) GTEST_SKIP() << ts::kChromium << " is missing (scripts/deps installs it)";
  }
};

TEST_F(ServedPageInChromium, ASeedsFoldersPageDrawsOneCurvePerSeedWithEveryRow) {
  const fs::path seeds = work_dir() / "seeds";
  ASSERT_EQ(
      ts::sh("run " + ts::data("tiny_learner.toml") + " --seeds 1-3 --trials 7 --out " + seeds.string()).code,
      0);
  ts::Served s =
      ts::start_autotelic({"serve", seeds.string(), "--port", "0"}, work_dir() / "seeds-serve.log");
  ASSERT_GT(s.port, 0) << ts::slurp(s.log);
  const std::string url = "http://127.0.0.1:" + std::to_string(s.port) + "/";
  const std::string dom = page_dom(url, "seeds");
  const std::map<std::string, int> points = curve_points(element(dom, "chart-score", "svg"));
  EXPECT_EQ(points.size(), 3u) << dom.substr(0, 2000);
  for (const char* seed : {"seed-1", "seed-2", "seed-3"}) {
    EXPECT_EQ(points.count(seed) ? points.at(seed) : -1, trials_rows(seeds / seed / "trials.csv")) << seed;
  }
  EXPECT_NE(element(dom, "chart-score", "svg").find("class=\"median\""), std::string::npos);
  // The same page with the network cut off but localhost: it loads and draws alike.
  const std::string cut = page_dom(url, "seeds-cut", kNetworkCut);
  EXPECT_EQ(curve_points(element(cut, "chart-score", "svg")), points);
  kill(s.pid, SIGINT);
  EXPECT_EQ(ts::wait_exit(s), 0);
}

// The cut-off above must be able to fail: with it, a page that fetches from outside is refused.
TEST_F(ServedPageInChromium, TheNetworkCutRefusesAnOutsideFetch) {
  const fs::path page = work_dir() / "outside.html";
  std::ofstream(page) << "<!DOCTYPE html><html><body><p id=\"got\">waiting</p><script>"
                         "fetch('http://example.com/').then(() => { got.textContent = 'reached'; },"
                         " () => { got.textContent = 'refused'; });</script></body></html>\n";
  const fs::path out = work_dir() / "outside.dom", log = work_dir() / "outside.log";
  ASSERT_EQ(ts::run_chromium("file://" + page.string(),
                             std::string("--virtual-time-budget=3000 ") + kNetworkCut + " --dump-dom",
                             work_dir() / "profile-outside", out, log),
            0);
  EXPECT_NE(ts::slurp(out).find(">refused<"), std::string::npos) << ts::slurp(out);
}

TEST_F(ServedPageInChromium, ALivePagesCameraImageChangesBetweenTwoMoments) {
  const fs::path out = work_dir() / "live";
  // Paced so that the run lasts the two looks (about 360 steps a trial at 150 steps a second); the camera's
  // noise makes every step's image its own, even where no body is in view.
  ts::Served s =
      ts::start_autotelic({"run", ts::data("tiny_learner.toml"), "--trials", "8", "--out", out.string(),
                           "--set", "camera.noise_sigma=0.05", "--serve", "0", "--live-rate", "150"},
                          work_dir() / "live-serve.log");
  ASSERT_GT(s.port, 0) << ts::slurp(s.log);
  const std::string url = "http://127.0.0.1:" + std::to_string(s.port) + "/";
  int w1 = 0, h1 = 0, w2 = 0, h2 = 0;
  const std::string first = page_dom(url, "live-1", kNetworkCut, kLivePageTimeMs);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  const std::string second = page_dom(url, "live-2", kNetworkCut, kLivePageTimeMs);
  const std::vector<unsigned char> a = camera_pixels(first, w1, h1), b = camera_pixels(second, w2, h2);
  ASSERT_EQ(a.size(), 400u) << first.substr(0, 3000);
  ASSERT_EQ(b.size(), 400u);
  EXPECT_EQ(w1, 40);
  EXPECT_EQ(h1, 10);
  EXPECT_NE(a, b);
  EXPECT_NE(first.find("data-state=\"running\""), std::string::npos);
  kill(s.pid, SIGINT);
  EXPECT_EQ(ts::wait_exit(s), 130);
}

}  // namespace
