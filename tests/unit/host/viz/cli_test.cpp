// The haptos-viz command line (host/viz/cli): parsing into options, and the program's behaviour on
// bad flags and files: one line on stderr, a non-zero exit, and no output file. The renders it
// makes on success are checked by the snapshot tests.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "options.hpp"

namespace haptos::viz::cli {
namespace {

namespace fs = std::filesystem;
const fs::path kData = HAPTOS_VIZ_TEST_DATA;
const std::string kUrdf = (kData / "test_arm.urdf").string();

ParseResult parse(std::vector<std::string> args) {
  args.insert(args.begin(), "haptos-viz");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  return parse_command_line(static_cast<int>(argv.size()), argv.data());
}

// Scratch files carry the process id: several build trees may run these tests at once.
fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("haptos-cli-" + std::to_string(::getpid()) + "-" + name);
}

std::string out_path() {
  return scratch("out.png").string();
}

TEST(CliParse, FullCommandLine) {
  const ParseResult r = parse({"--urdf", kUrdf, "--q", "0.1,-0.2,3e-1,0.01", "--out", out_path(),
                               "--size", "1280x720", "--camera", "1,-1,0.8,0,0,0.3,30", "--title",
                               "test arm", "--view", "top", "--supersample", "3"});
  ASSERT_EQ(r.action, ParseResult::Action::kRun) << r.message;
  const auto& robot = std::get<RobotSource>(r.options.source);
  EXPECT_EQ(robot.urdf, kUrdf);
  EXPECT_EQ(robot.q, (std::vector<double>{0.1, -0.2, 0.3, 0.01}));
  EXPECT_EQ(std::get<PngOutput>(r.options.output).path, out_path());
  EXPECT_EQ(r.options.view.width_px, 1280);
  EXPECT_EQ(r.options.view.height_px, 720);
  ASSERT_TRUE(r.options.view.camera.has_value());
  EXPECT_EQ(r.options.view.camera->position_m, Eigen::Vector3d(1, -1, 0.8));
  EXPECT_EQ(r.options.view.camera->target_m, Eigen::Vector3d(0, 0, 0.3));
  EXPECT_EQ(r.options.view.camera->fov_y_deg, 30.0);
  EXPECT_EQ(r.options.view.title, "test arm");
  EXPECT_EQ(r.options.view.preset, CameraView::kTop);
  EXPECT_EQ(r.options.view.supersample, 3);
}

TEST(CliParse, Defaults) {
  const ParseResult r = parse({"--urdf", kUrdf, "--out", out_path()});
  ASSERT_EQ(r.action, ParseResult::Action::kRun) << r.message;
  EXPECT_TRUE(std::get<RobotSource>(r.options.source).q.empty());
  EXPECT_EQ(r.options.view.width_px, kDefaultWidth_px);
  EXPECT_EQ(r.options.view.height_px, kDefaultHeight_px);
  EXPECT_FALSE(r.options.view.camera.has_value());
  EXPECT_EQ(r.options.view.preset, CameraView::kIso);
}

TEST(CliParse, MultisamplingReplacesSupersampling) {
  const ParseResult r = parse({"--urdf", kUrdf, "--out", out_path(), "--msaa", "4"});
  ASSERT_EQ(r.action, ParseResult::Action::kRun) << r.message;
  EXPECT_EQ(r.options.view.supersample, 1);
  EXPECT_EQ(r.options.view.multisample, 4);
}

TEST(CliParse, FxaaReplacesSupersampling) {
  const ParseResult r = parse({"--urdf", kUrdf, "--out", out_path(), "--fxaa"});
  ASSERT_EQ(r.action, ParseResult::Action::kRun) << r.message;
  EXPECT_EQ(r.options.view.supersample, 1);
  EXPECT_EQ(r.options.view.multisample, 0);
  EXPECT_TRUE(r.options.view.fxaa);
}

TEST(CliParse, NegativeJointValues) {
  const ParseResult r = parse({"--urdf", kUrdf, "--q", "-0.5,-1,2,0", "--out", out_path()});
  ASSERT_EQ(r.action, ParseResult::Action::kRun) << r.message;
  EXPECT_EQ(std::get<RobotSource>(r.options.source).q, (std::vector<double>{-0.5, -1, 2, 0}));
}

TEST(CliParse, HelpIsNotAnError) {
  const ParseResult r = parse({"--help"});
  EXPECT_EQ(r.action, ParseResult::Action::kHelp);
  EXPECT_NE(r.message.find("--urdf"), std::string::npos);
}

// Each bad command line is refused with a message on one line that names what is wrong.
TEST(CliParse, BadFlagsAreNamed) {
  const std::string out = out_path();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--urdf", kUrdf, "--out", out, "--size", "640"}, "--size: '640' is not WIDTHxHEIGHT"},
      {{"--urdf", kUrdf, "--out", out, "--size", "0x480"}, "--size: 0x480 is outside"},
      {{"--urdf", kUrdf, "--out", out, "--q", "0.1,x"}, "--q: 'x' is not a number"},
      {{"--urdf", kUrdf, "--out", out, "--q", "0.1,,2"}, "--q: '' is not a number"},
      {{"--urdf", kUrdf, "--out", out, "--q", "nan"}, "--q: 'nan' is not a number"},
      {{"--urdf", kUrdf, "--out", out, "--camera", "1,2,3"},
       "--camera: expected px,py,pz,tx,ty,tz[,fov]"},
      {{"--urdf", kUrdf, "--out", out, "--camera", "1,2,3,1,2,3"}, "--camera: position and target"},
      {{"--urdf", kUrdf, "--out", out, "--camera", "1,2,3,0,0,0,180"},
       "--camera: the field of view"},
      {{"--urdf", kUrdf, "--out", out, "--view", "sideways"}, "--view: 'sideways' is not one of"},
      {{"--urdf", kUrdf, "--out", "x.jpg"}, "--out: 'x.jpg' must name a .png file"},
      {{"--urdf", kUrdf, "--out", "/no/such/dir/x.png"}, "--out: the directory '/no/such/dir'"},
      {{"--urdf", "/no/such.urdf", "--out", out}, "--urdf: '/no/such.urdf' is not a file"},
      {{"--out", out}, "--urdf is required"},
      {{"--urdf", kUrdf, "--out", out, "--frobnicate"}, "frobnicate"},
      {{"--urdf", kUrdf, "--out", out, "--supersample", "9"}, "--supersample"},
      {{"--urdf", kUrdf, "--out", out, "--supersample", "2", "--msaa", "4"},
       "--msaa and --supersample exclude"},
      {{"--urdf", kUrdf, "--out", out, "--msaa", "1"}, "--msaa: 1 is not 2 or more"},
      {{"--urdf", kUrdf, "--out", out, "--fxaa", "--msaa", "4"}, "--fxaa and --msaa exclude"},
      {{"--urdf", kUrdf, "--out", out, "--fxaa", "--supersample", "2"},
       "--fxaa and --supersample exclude"},
  };
  for (const auto& [args, expected] : cases) {
    const ParseResult r = parse(args);
    EXPECT_EQ(r.action, ParseResult::Action::kError) << expected;
    EXPECT_NE(r.message.find(expected), std::string::npos) << "got: " << r.message;
    EXPECT_EQ(r.message.find('\n'), std::string::npos) << "not one line: " << r.message;
  }
}

struct Run {
  int exit_code;
  std::string err;
};

// Runs the real program; stderr is captured through a file.
Run run_program(const std::string& args) {
  const fs::path err = scratch("stderr.txt");
  const std::string command =
      std::string("'") + HAPTOS_VIZ_EXE + "' " + args + " 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  std::ifstream in(err);
  std::stringstream s;
  s << in.rdbuf();
  fs::remove(err);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, s.str()};
}

void expect_one_line_failure(const std::string& args, int exit_code, const std::string& contains) {
  SCOPED_TRACE(args);
  fs::remove(out_path());
  const Run r = run_program(args);
  EXPECT_EQ(r.exit_code, exit_code);
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.rfind("haptos-viz: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(contains), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out_path()));
}

TEST(CliProgram, BadFlagsExitWithUsageErrorAndWriteNothing) {
  const std::string out = " --out '" + out_path() + "'";
  expect_one_line_failure("--urdf '" + kUrdf + "'" + out + " --size 12", 2, "--size");
  expect_one_line_failure("--urdf /no/such.urdf" + out, 2, "/no/such.urdf");
  expect_one_line_failure("--urdf '" + kUrdf + "'" + out + " --bogus", 2, "bogus");
}

TEST(CliProgram, BadFilesAndValuesFailAndWriteNothing) {
  const std::string out = " --out '" + out_path() + "'";
  expect_one_line_failure("--urdf '" + kUrdf + "' --q 1,2" + out, 1,
                          "4 actuated joints (joint1, joint2, joint3, finger_left_joint) but 2");
  const fs::path junk = scratch("junk.urdf");
  std::ofstream(junk) << "<robot name='x'><link name='a'/><link name='b'/></robot>";
  expect_one_line_failure("--urdf '" + junk.string() + "'" + out, 1, "URDF " + junk.string());
  fs::remove(junk);
}

}  // namespace
}  // namespace haptos::viz::cli
