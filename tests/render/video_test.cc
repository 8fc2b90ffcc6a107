#include "render/video.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

#include "tests/support/temp_dir.h"
#include "tests/support/video_probe.h"

namespace snookie::render {
namespace {

namespace fs = std::filesystem;

class VideoTest : public ::testing::Test {
 protected:
  test::TempDir tmp_{"snookie-video-test"};
  const fs::path dir_ = tmp_.path();
};

TEST_F(VideoTest, HasTheRequestedSizeAndFrameCount) {
  const fs::path file = dir_ / "moving.mp4";
  VideoOptions o;
  o.width = 320;
  o.height = 240;
  o.fps = 25;
  o.preset = "ultrafast";
  {
    VideoEncoder v(file, o);
    for (int k = 0; k < 37; ++k) {
      Image img(o.width, o.height, {20, 40, 60, 255});
      for (int y = 100; y < 140; ++y) {
        for (int x = 0; x < 20; ++x) img.at((x + 8 * k) % o.width, y) = {255, 255, 0, 255};
      }
      v.add(img);
    }
    EXPECT_FALSE(fs::exists(file)) << "the video appears only when finished";
    v.finish();
    EXPECT_EQ(v.frames(), 37);
  }
  ASSERT_TRUE(fs::is_regular_file(file));
  const std::string probe = testing_support::probe_video(file);
  EXPECT_NE(probe.find("width=320"), std::string::npos) << probe;
  EXPECT_NE(probe.find("height=240"), std::string::npos) << probe;
  EXPECT_NE(probe.find("nb_read_frames=37"), std::string::npos) << probe;
  EXPECT_NE(probe.find("codec_name=h264"), std::string::npos) << probe;
  EXPECT_NE(probe.find("pix_fmt=yuv420p"), std::string::npos) << probe;
}

TEST_F(VideoTest, AnAbandonedVideoLeavesNothing) {
  const fs::path file = dir_ / "abandoned.mp4";
  {
    VideoOptions o;
    o.width = 64;
    o.height = 48;
    VideoEncoder v(file, o);
    v.add(Image(64, 48));
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(VideoTest, RejectsOddSizesAndWrongFrames) {
  VideoOptions o;
  o.width = 321;
  o.height = 240;
  EXPECT_THROW(VideoEncoder(dir_ / "odd.mp4", o), std::runtime_error);
  o.width = 320;
  VideoEncoder v(dir_ / "ok.mp4", o);
  EXPECT_THROW(v.add(Image(100, 100)), std::runtime_error);
}

}  // namespace
}  // namespace snookie::render
