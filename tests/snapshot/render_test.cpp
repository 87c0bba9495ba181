// Properties of the renderer (host/viz/renderer) a user relies on: the same scene gives the same
// pixels, edges are anti-aliased, text is dark on its light panel where the label says, errors
// name what is wrong, and haptos-viz writes exactly what the scene builder draws.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <tuple>

#include "haptos/viz/error.hpp"
#include "haptos/viz/urdf_robot.hpp"
#include "robot_snapshot.hpp"
#include "scenes.hpp"

namespace haptos::viz::snapshot {
namespace {

const std::filesystem::path kTestData = HAPTOS_VIZ_TEST_DATA;

int luma(const Image& img, int x, int y) {
  const std::size_t o = img.offset(x, y);
  return (img.rgb[o] + img.rgb[o + 1] + img.rgb[o + 2]) / 3;
}

// A dark square seen straight from above on a white background, lit only by ambient light, so
// every pixel is one of two colours unless an edge pixel mixes them.
Scene flat_square() {
  Scene scene;
  scene.ground.visible = false;
  scene.lights.clear();
  scene.ambient.sky = scene.ambient.ground = {1.0f, 1.0f, 1.0f};
  scene.background_top = scene.background_bottom = {1.0f, 1.0f, 1.0f, 1.0f};
  Shape& square = scene.shapes.emplace_back();
  square.geometry = Box{{0.5, 0.5, 0.01}};
  // Turned 17° so that its edges cross pixels at every fraction.
  square.T_world_shape.linear() =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  square.material.color = {0.1f, 0.1f, 0.1f, 1.0f};
  square.material.specular = 0.0f;
  scene.camera.position_m = {0.0, 0.0, 2.0};
  scene.camera.target_m = {0.0, 0.0, 0.0};
  scene.camera.up = Eigen::Vector3d::UnitY();
  return scene;
}

std::size_t mixed_pixels(const Image& img, int dark, int light) {
  std::size_t n = 0;
  for (int y = 0; y < img.height_px; ++y) {
    for (int x = 0; x < img.width_px; ++x) {
      const int l = luma(img, x, y);
      if (l > dark + 8 && l < light - 8) ++n;
    }
  }
  return n;
}

TEST(Render, SameScenesSamePixelsOnACoreContext) {
  const RendererInfo& info = renderer().info();
  std::printf("render: GL_VERSION %s, GL_RENDERER %s\n", info.gl_version.c_str(),
              info.gl_renderer.c_str());
  EXPECT_NE(info.gl_version.find("Core Profile"), std::string::npos) << info.gl_version;
  const Scene scene = primitives_scene();
  const Image a = renderer().render(scene, kWidth_px, kHeight_px);
  const Image b = renderer().render(scene, kWidth_px, kHeight_px);
  EXPECT_EQ(a.rgb, b.rgb);
  // A second renderer (a fresh context, fresh shader compiles) draws the same.
  Renderer other;
  EXPECT_EQ(other.render(scene, kWidth_px, kHeight_px).rgb, a.rgb);
}

// The renderer draws the shadow map again only when a caster, the light or the map changed
// (renderer.cpp, shadow_key). A small cube moved inside the scene's bounds, so that the shadow
// camera stays where it was, must cast its shadow where it now is: the renderer that drew the
// cube at its first place draws the moved scene exactly as a fresh renderer does.
TEST(Render, ShadowMapFollowsAMovedCaster) {
  constexpr double kCubeHalf_m = 0.03;
  Scene scene = primitives_scene();
  const Bounds bounds = scene_bounds(scene);
  Shape& cube = scene.shapes.emplace_back();
  cube.geometry = Box{{kCubeHalf_m, kCubeHalf_m, kCubeHalf_m}};
  cube.material.color = {0.8f, 0.3f, 0.2f, 1.0f};
  const Eigen::Vector3d at = bounds.center_m();
  cube.T_world_shape.translation() = at;
  const Image first = renderer().render(scene, kWidth_px, kHeight_px);
  Scene moved = scene;
  moved.shapes.back().T_world_shape.translation() = at + Eigen::Vector3d(0.05, 0.04, 0.0);
  ASSERT_EQ(scene_bounds(moved).min_m, scene_bounds(scene).min_m);
  ASSERT_EQ(scene_bounds(moved).max_m, scene_bounds(scene).max_m);
  const Image again = renderer().render(moved, kWidth_px, kHeight_px);
  EXPECT_NE(again.rgb, first.rgb);
  Renderer fresh;
  EXPECT_EQ(again.rgb, fresh.render(moved, kWidth_px, kHeight_px).rgb);
}

// The renderer compiles one mesh program per light count (shaders.cpp): a light of zero colour
// adds nothing, so the program for one more light, given such a light, must draw the same pixels
// as the program for the scene's own count. Compares every count from one to the maximum.
TEST(Render, EveryLightCountsProgramShadesTheSame) {
  constexpr int kShaderLights = 4;  // kMaxShaderLights, host/viz/src/frame_setup.hpp
  Scene scene = primitives_scene();
  scene.lights.resize(1);
  for (int count = 1; count < kShaderLights; ++count) {
    Scene padded = scene;
    DirectionalLight dark;
    dark.direction = {0.3, -0.2, -1.0};
    dark.color = Eigen::Vector3f::Zero();
    padded.lights.push_back(dark);
    const Image own = renderer().render(scene, 320, 240);
    const Image more = renderer().render(padded, 320, 240);
    EXPECT_EQ(own.rgb, more.rgb) << count << " lights against " << count + 1;
    DirectionalLight fill;
    fill.direction = {-0.5, 0.4, -0.6};
    fill.color = {0.2f, 0.2f, 0.25f};
    scene.lights.push_back(fill);
  }
}

TEST(Render, AntiAliasingSmoothsEdges) {
  const Scene scene = flat_square();
  RendererOptions aliased;
  aliased.supersample = 1;
  Renderer plain(aliased);
  RendererOptions msaa;
  msaa.supersample = 1;
  msaa.multisample = 4;
  Renderer multisampled(msaa);
  RendererOptions post;
  post.supersample = 1;
  post.fxaa = true;
  Renderer fxaa(post);
  const Image hard = plain.render(scene, 320, 240);
  const Image supersampled = renderer().render(scene, 320, 240);  // the default, 2 × 2 samples
  const Image resolved = multisampled.render(scene, 320, 240);
  const Image filtered = fxaa.render(scene, 320, 240);
  const int dark = luma(supersampled, 160, 120);
  const int light = luma(supersampled, 2, 2);
  ASSERT_LT(dark, 60);
  ASSERT_GT(light, 240);
  // Without anti-aliasing every pixel is square or background; with it the edges are blended.
  // The square's outline is 4 × 0.5 m, 4 × 0.5 · 240 / (2 · 2 tan 20°) ≈ 330 px long, and with
  // four samples a pixel about three quarters of the pixels it crosses come out mixed.
  const std::size_t none = mixed_pixels(hard, dark, light);
  const std::size_t ss = mixed_pixels(supersampled, dark, light);
  const std::size_t ms = mixed_pixels(resolved, dark, light);
  const std::size_t fx = mixed_pixels(filtered, dark, light);
  EXPECT_EQ(none, 0u);
  EXPECT_GT(ss, 200u);
  EXPECT_GT(ms, 200u);
  // FXAA blends a band about two pixels wide along the outline its luma test finds (572 pixels
  // measured): at least half of the ≈ 330 the outline crosses must come out mixed.
  EXPECT_GT(fx, 165u);
  std::printf(
      "render: edge pixels blended: %zu without anti-aliasing, %zu at 2x2 supersampling, "
      "%zu at 4x multisampling, %zu with FXAA\n",
      none, ss, ms, fx);
}

TEST(Render, LabelTextIsDarkOnItsPanel) {
  Scene scene = flat_square();
  scene.shapes.clear();
  scene.background_top = scene.background_bottom = {0.3f, 0.4f, 0.5f, 1.0f};  // a dark backdrop
  Label label;
  label.text = "Fn = 2.50 N";
  label.size_px = 16.0f;
  label.p_screen_px = {40.0, 30.0};
  scene.labels.push_back(label);
  const Image img = renderer().render(scene, kWidth_px, kHeight_px);
  // Inside the text block (16 px em: about 19 px tall, 90 px wide): dark ink on the light panel.
  int darkest = 255;
  int ink = 0;
  int panel = 0;
  for (int y = 30; y < 49; ++y) {
    for (int x = 40; x < 130; ++x) {
      const int l = luma(img, x, y);
      darkest = std::min(darkest, l);
      ink += l < 100 ? 1 : 0;
      panel += l > 200 ? 1 : 0;
    }
  }
  EXPECT_LT(darkest, 60);
  // Glyph strokes cover roughly a tenth of a text block; the rest is panel.
  EXPECT_GT(ink, 90 * 19 / 25);
  EXPECT_GT(panel, 90 * 19 / 2);
  // Outside the panel the backdrop is untouched.
  EXPECT_LT(luma(img, 300, 300), 120);
  // And it is the text that is drawn: another string gives other pixels.
  scene.labels[0].text = "Ft = 0.75 N";
  EXPECT_NE(renderer().render(scene, kWidth_px, kHeight_px).rgb, img.rgb);
}

TEST(Render, ErrorsNameTheProblem) {
  try {
    renderer().render(primitives_scene(), 0, 480);
    FAIL() << "a zero-width image was rendered";
  } catch (const VizError& e) {
    EXPECT_NE(std::string(e.what()).find("image size 0x480"), std::string::npos) << e.what();
  }
  for (const auto& [ss, ms, expected] :
       {std::tuple{2, 4, "exclude each other"}, std::tuple{1, 64, "offers at most"},
        std::tuple{9, 0, "supersample 9 is outside"}, std::tuple{1, 1, "multisample 1"}}) {
    RendererOptions o;
    o.supersample = ss;
    o.multisample = ms;
    try {
      Renderer r(o);
      FAIL() << "supersample " << ss << ", multisample " << ms << " was accepted";
    } catch (const VizError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
  RendererOptions bad_font;
  bad_font.font_path = "/no/such/font.ttf";
  try {
    Renderer r(bad_font);
    FAIL() << "a missing font was accepted";
  } catch (const VizError& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/font.ttf"), std::string::npos) << e.what();
  }
  Scene scene = primitives_scene();
  auto broken = std::make_shared<TriangleMesh>();
  broken->positions_m = {Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitX(),
                         Eigen::Vector3f::UnitY()};
  broken->normals = broken->positions_m;
  broken->triangles = {{0, 1, 7}};
  scene.shapes.emplace_back().geometry = MeshRef{broken};
  try {
    renderer().render(scene, 64, 48);
    FAIL() << "a triangle index beyond the vertices was drawn";
  } catch (const VizError& e) {
    EXPECT_NE(std::string(e.what()).find("triangle index 7 beyond its 3 vertices"),
              std::string::npos)
        << e.what();
  }
}

// haptos-viz end to end: the PNG it writes is pixel for pixel the render of the scene builder.
TEST(CliRender, WritesWhatTheSceneBuilderDraws) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() /
      ("haptos-viz-cli-render-" + std::to_string(::getpid()) + ".png");  // unique per process
  std::filesystem::remove(out);
  const std::string urdf = (kTestData / "test_arm.urdf").string();
  const std::string command =
      std::string("'") + HAPTOS_VIZ_EXE + "' --urdf '" + urdf +
      "' --q=-0.4,0.5,1.2,0.01 --size 400x300 --camera 1.2,-0.9,0.9,0,0,0.4,35"
      " --title 'test arm' --out '" +
      out.string() + "'";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
  const Image written = read_png(out);

  cli::ViewOptions view;
  view.width_px = 400;
  view.height_px = 300;
  view.camera = cli::UserCamera{{1.2, -0.9, 0.9}, {0.0, 0.0, 0.4}, 35.0};
  view.title = "test arm";
  const Scene scene = cli::robot_snapshot_scene(load_urdf(urdf), {-0.4, 0.5, 1.2, 0.01}, view);
  EXPECT_EQ(written.rgb, renderer().render(scene, 400, 300).rgb);
  std::filesystem::remove(out);
}

}  // namespace
}  // namespace haptos::viz::snapshot
