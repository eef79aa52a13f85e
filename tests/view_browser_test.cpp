// `fibtree view` pages in a real headless browser: Chromium with WebGL on software rendering
// (SwiftShader). Each page is opened with #probe, which makes it check its own drawing; the test
// reads the status element back from the DOM and compares it with fibtree's own numbers.
// Skips (with a message) only when no browser can be started; screenshots land in the build folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "view.hpp"

namespace {

namespace fs = std::filesystem;
using fibtree::testing::CliRun;
using fibtree::testing::runCli;

std::string runShell(const std::string& command, int* exit_code = nullptr) {
  std::string out;
  FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int status = pclose(pipe);
  if (exit_code) *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

// Headless Chromium, software WebGL: the flags the ecosystem notes verified on this kind of machine.
std::string browserCommand(const std::string& profile) {
  const char* chosen = std::getenv("FIBTREE_BROWSER");
  std::string browser = chosen ? chosen : "chromium-headless-shell";
  return browser + " --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader --disable-quic --no-first-run"
                   " --disable-background-networking --disable-component-update --disable-sync"
                   " --window-size=1000,700 --user-data-dir=" + profile;
}

// The revision of the three.js the program inlines (read from the same Debian file).
std::string installedThreeRevision() {
  std::ifstream in(FIBTREE_THREE_JS);
  std::stringstream text;
  text << in.rdbuf();
  std::smatch m;
  const std::string s = text.str();
  return std::regex_search(s, m, std::regex("REVISION=\"([0-9]+)\"")) ? std::string("r").append(m[1].str()) : "";
}

std::map<std::string, std::string> statusAttributes(const std::string& dom) {
  std::map<std::string, std::string> out;
  std::smatch element;
  if (!std::regex_search(dom, element, std::regex("<div id=\"fibtree-status\"([^>]*)>"))) return out;
  const std::string attrs = element[1].str();
  const std::regex attr("data-([a-z0-9-]+)=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(attrs.begin(), attrs.end(), attr); it != std::sregex_iterator(); ++it)
    out[(*it)[1].str()] = (*it)[2].str();
  return out;
}

class ViewInBrowser : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_dir_ = fs::path(FIBTREE_VIEW_TEST_DIR);
    fs::create_directories(out_dir_);
    const std::string profile = (out_dir_ / "profile-probe").string();
    fs::remove_all(profile);
    int code = -1;
    const std::string dom = runShell(browserCommand(profile) + " --dump-dom 'data:text/html,<p id=ok>started</p>'", &code);
    fs::remove_all(profile);
    browser_ok_ = dom.find("started") != std::string::npos;
    if (!browser_ok_) std::cerr << "browser check: exit " << code << ", output '" << dom.substr(0, 200) << "'\n";
  }

  // Solves (options give a quick, reproducible result), writes the page, opens it with #probe and
  // checks what the page reports against the scenario.
  void check(const std::string& scenario, const std::string& solve_options, const std::string& view_options = "") {
    if (!browser_ok_)
      GTEST_SKIP() << "cannot start a headless browser (" << browserCommand("DIR")
                   << "); install chromium-headless-shell (scripts/install-deps.sh) or set FIBTREE_BROWSER";
    const std::string result = (out_dir_ / (scenario + ".json")).string();
    const std::string page = (out_dir_ / (scenario + ".html")).string();
    const std::string screenshot = (out_dir_ / (scenario + ".png")).string();
    fs::remove(page);
    fs::remove(screenshot);
    const CliRun solved = runCli("solve " + scenario + " " + solve_options + " --threads 1 --output " + result + " --quiet");
    ASSERT_TRUE(solved.exit_code == 0 || solved.exit_code == 1) << solved.output;
    {
      std::ifstream in(result);
      const nlohmann::json j = nlohmann::json::parse(in);
      ASSERT_GE(j.at("path").size(), 2u) << "the planner left no path to play: " << j.dump().substr(0, 300);
    }
    const CliRun viewed = runCli("view " + scenario + " " + result + " --out " + page + " " + view_options);
    ASSERT_EQ(viewed.exit_code, 0) << viewed.output;
    ASSERT_TRUE(fs::exists(page));

    const std::string profile = (out_dir_ / ("profile-" + scenario)).string();
    fs::remove_all(profile);
    const std::string dom = runShell(browserCommand(profile) + " --virtual-time-budget=5000 --screenshot=" + screenshot +
                                     std::string(" --dump-dom 'file://").append(fs::absolute(page).string()).append("#probe'"));
    fs::remove_all(profile);
    const auto status = statusAttributes(dom);
    ASSERT_FALSE(status.empty()) << "no status element in the DOM:\n" << dom.substr(0, 2000);
    ASSERT_EQ(status.at("ready"), "1") << "page error: " << (status.count("error") ? status.at("error") : "-");

    const fibtree::engine::Problem problem = fibtree::scenarios::loadFile(fibtree::scenarios::resolve(scenario));
    std::size_t links = 0;
    for (const auto& r : problem.robots) links += r.model->links().size();
    EXPECT_EQ(status.at("three"), installedThreeRevision());
    EXPECT_EQ(status.at("links"), std::to_string(links));
    EXPECT_EQ(status.at("robots"), std::to_string(problem.robots.size()));
    EXPECT_EQ(status.at("frames"), "240");
    EXPECT_EQ(status.at("frame-after-slider"), "239");
    if (!view_options.empty()) {  // --tree: every kept vertex drawn once per robot of its node
      std::ifstream in(result);
      const nlohmann::json j = nlohmann::json::parse(in);
      std::size_t points = 0;
      for (const auto& t : j.at("search_trees")) points += t.at("states").size() * problem.robots.size();
      EXPECT_GT(points, 0u);
      EXPECT_EQ(status.at("tree-points"), std::to_string(points));
    } else {
      EXPECT_EQ(status.at("tree-points"), "0");
    }

    // Robot 0's first link where fibtree's forward kinematics put it at the start.
    const auto& robot = problem.robots.front();
    std::vector<Eigen::Isometry3d> poses(robot.model->links().size());
    robot.model->linkPoses(problem.start.data() + robot.state_offset, poses.data());
    std::stringstream shown(status.at("start-link0"));
    for (int axis = 0; axis < 3; ++axis) {
      double v = 0.0;
      char comma = 0;
      shown >> v;
      if (axis < 2) shown >> comma;
      EXPECT_NEAR(v, poses[0].translation()[axis], 2e-5) << "axis " << axis << " of " << status.at("start-link0");
    }
    // The pixel under that link shows robot 0 (id pass) and is not background in the picture.
    EXPECT_EQ(status.at("start-id"), "1") << "at pixel " << status.at("probe-pixel");
    EXPECT_EQ(status.at("start-pixel-is-background"), "0");
    // Moving the slider to the end changes the picture.
    EXPECT_GT(std::stol(status.at("changed-pixels")), 300);
    ASSERT_TRUE(fs::exists(screenshot));
    EXPECT_GT(fs::file_size(screenshot), 10000u);
    std::cout << scenario << ": " << status.at("links") << " links, " << status.at("frames") << " frames, "
              << status.at("changed-pixels") << " pixels change along the slider; screenshot " << screenshot << "\n";
  }

  static inline fs::path out_dir_;
  static inline bool browser_ok_ = false;
};

TEST_F(ViewInBrowser, DisksInCrossing) { check("disks-in-crossing", "--seed 1 --time-limit 30 --save-trees 5000", "--tree"); }

TEST_F(ViewInBrowser, Warehouse) { check("warehouse", "--seed 1 --tree decomposition --time-limit 60"); }

// Sixteen drones (96 DoF) do not solve within a test's budget: the page plays the bare RRT's path
// to the vertex nearest the goal after 4 s (seed 3 has one after 0.5 s here).
TEST_F(ViewInBrowser, DronesInPipe) { check("drones-in-pipe", "--seed 3 --planner rrt --time-limit 4"); }

// No browser needed: --tree draws the search trees the result carries and thins them to the size cap.
TEST(ViewPage, SearchTreesThinnedToTheCap) {
  const fs::path dir = fs::path(FIBTREE_VIEW_TEST_DIR) / "cap";
  fs::create_directories(dir);
  const std::string result = (dir / "maze.json").string();
  // Range 0.1 (the scenario file's former setting): many short edges, a tree large enough to cap.
  const CliRun solved = runCli("solve disks-in-maze --planner rrt --range 0.1 --seed 1 --threads 1 --time-limit 2 --save-trees 100000 --quiet --output " + result);
  ASSERT_TRUE(solved.exit_code == 0 || solved.exit_code == 1) << solved.output;
  std::ifstream in(result);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j.at("search_trees").size(), 1u);
  const auto& tree = j["search_trees"][0];
  EXPECT_EQ(tree.at("states").size(), tree.at("parents").size());
  EXPECT_EQ(tree.at("total_vertices").get<std::uint64_t>(), j.at("vertices").get<std::uint64_t>());
  EXPECT_EQ(tree["parents"][0], -1);
  EXPECT_EQ(tree["states"][0], j["path"][0]) << "the tree grows from the start";

  auto view = [&](const std::string& name, const std::string& options) {
    const std::string page = (dir / name).string();
    const CliRun run = runCli("view disks-in-maze " + result + " --out " + page + " " + options);
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return std::make_pair(fs::file_size(page), run.output);
  };
  const auto bare = view("bare.html", "");
  const auto full = view("full.html", "--tree");
  ASSERT_GT(full.first, bare.first + 200000) << "the tree is too small to test the cap: " << full.second;
  EXPECT_EQ(full.second.find("thinned"), std::string::npos) << full.second;
  const double cap_mb = (bare.first + (full.first - bare.first) / 3.0) / 1048576.0;
  const auto capped = view("capped.html", "--tree --max-mb " + std::to_string(cap_mb));
  EXPECT_LE(capped.first, cap_mb * 1048576.0);
  EXPECT_GT(capped.first, bare.first);
  EXPECT_NE(capped.second.find("thinned to fit"), std::string::npos) << capped.second;
  std::ifstream page(dir / "capped.html");
  const std::string text((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"trees_capped\":true"), std::string::npos);
}

// The page's triangles are the checker's shapes: closed, wound outwards, on the shapes' surfaces.
struct MeshCheck {
  double volume = 0.0;    // signed: positive when wound outwards
  int open_edges = 0;     // edges of non-degenerate triangles without their reverse
  double min_radius = 1e300, max_radius = 0.0;
};

MeshCheck checkMesh(const fibtree::cli::TriangleMesh& m) {
  MeshCheck out;
  auto vertex = [&](std::uint32_t i) {
    return Eigen::Vector3d(m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]);
  };
  auto key = [&](const Eigen::Vector3d& v) {
    return std::to_string(std::llround(v.x() * 1e5)) + "," + std::to_string(std::llround(v.y() * 1e5)) + "," +
           std::to_string(std::llround(v.z() * 1e5));
  };
  std::map<std::pair<std::string, std::string>, int> edges;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const Eigen::Vector3d a = vertex(m.indices[t]), b = vertex(m.indices[t + 1]), c = vertex(m.indices[t + 2]);
    out.volume += a.dot(b.cross(c)) / 6.0;
    if ((b - a).cross(c - a).norm() < 1e-9) continue;  // the poles' zero-area triangles
    edges[{key(a), key(b)}]++;
    edges[{key(b), key(c)}]++;
    edges[{key(c), key(a)}]++;
  }
  for (const auto& [edge, n] : edges)
    if (n != 1 || !edges.count({edge.second, edge.first})) ++out.open_edges;
  for (std::size_t i = 0; i < m.positions.size() / 3; ++i) {
    const double r = vertex(static_cast<std::uint32_t>(i)).norm();
    out.min_radius = std::min(out.min_radius, r);
    out.max_radius = std::max(out.max_radius, r);
  }
  return out;
}

TEST(ViewGeometry, PrimitivesAreClosedAndOnTheShapes) {
  using fibtree::collision::Shape;
  const double pi = 3.14159265358979323846;
  const MeshCheck box = checkMesh(fibtree::cli::triangulate(Shape::box({1.0, 2.0, 3.0})));
  EXPECT_NEAR(box.volume, 6.0, 1e-6);
  EXPECT_EQ(box.open_edges, 0);
  EXPECT_NEAR(box.max_radius, std::sqrt(0.25 + 1 + 2.25), 1e-6);

  const MeshCheck cylinder = checkMesh(fibtree::cli::triangulate(Shape::cylinder(0.5, 2.0)));
  EXPECT_NEAR(cylinder.volume, 0.5 * 32 * 0.25 * std::sin(2 * pi / 32) * 2.0, 1e-6);  // the inscribed prism
  EXPECT_EQ(cylinder.open_edges, 0);

  const MeshCheck sphere = checkMesh(fibtree::cli::triangulate(Shape::sphere(0.7)));
  EXPECT_EQ(sphere.open_edges, 0);
  EXPECT_NEAR(sphere.min_radius, 0.7, 1e-6);
  EXPECT_NEAR(sphere.max_radius, 0.7, 1e-6);
  EXPECT_LT(sphere.volume, 4.0 / 3 * pi * 0.343);
  EXPECT_GT(sphere.volume, 0.95 * 4.0 / 3 * pi * 0.343);

  const MeshCheck capsule = checkMesh(fibtree::cli::triangulate(Shape::capsule(0.5, 2.0)));
  EXPECT_EQ(capsule.open_edges, 0);
  const double capsule_volume = pi * 0.25 * 2.0 + 4.0 / 3 * pi * 0.125;
  EXPECT_LT(capsule.volume, capsule_volume);
  EXPECT_GT(capsule.volume, 0.95 * capsule_volume);
  EXPECT_NEAR(capsule.max_radius, 1.5, 1e-6);
}

TEST(ViewGeometry, MeshesKeepTheirTriangles) {
  using fibtree::collision::Shape;
  const Shape tetra = Shape::mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  const fibtree::cli::TriangleMesh m = fibtree::cli::triangulate(tetra);
  ASSERT_EQ(m.positions.size(), 12u);
  ASSERT_EQ(m.indices.size(), 12u);
  for (std::size_t i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m.positions[3 * i + k], static_cast<float>(tetra.vertices[i][k]));
  for (std::size_t t = 0; t < 4; ++t)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m.indices[3 * t + k], static_cast<std::uint32_t>(tetra.triangles[t][k]));
  EXPECT_NEAR(checkMesh(m).volume, 1.0 / 6, 1e-7);
}

}  // namespace
