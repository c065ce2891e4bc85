// Tests of the stderr progress line.
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include <gamecam/render/progress_line.h>

namespace gamecam::render {
namespace {

std::string contentsOf(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string text;
  int c;
  while ((c = std::fgetc(file)) != EOF) text += static_cast<char>(c);
  return text;
}

TEST(ProgressLine, ShowsFrameRateAndTimeLeft) {
  EXPECT_EQ(ProgressLine::format(120, 1200, 2.0), "frame 120/1200  60.0 fps  ETA 0:18");
  EXPECT_EQ(ProgressLine::format(30, 0, 1.0), "frame 30  30.0 fps");
  EXPECT_EQ(ProgressLine::format(0, 100, 0.0), "frame 0/100  -- fps");
  EXPECT_EQ(ProgressLine::format(10, 100000, 1.0), "frame 10/100000  10.0 fps  ETA 2:46:39");
}

TEST(ProgressLine, StaysSilentWhenTheStreamIsNotATerminal) {
  std::FILE* file = std::tmpfile();
  {
    ProgressLine progress(10, ProgressMode::Auto, file);
    EXPECT_FALSE(progress.enabled());
    for (int i = 1; i <= 10; ++i) progress.update(i);
  }
  EXPECT_EQ(contentsOf(file), "");
  std::fclose(file);
}

TEST(ProgressLine, StaysSilentWhenQuiet) {
  std::FILE* file = std::tmpfile();
  {
    ProgressLine progress(10, ProgressMode::Never, file);
    for (int i = 1; i <= 10; ++i) progress.update(i);
  }
  EXPECT_EQ(contentsOf(file), "");
  std::fclose(file);
}

TEST(ProgressLine, RedrawsInPlaceAndEndsWithTheTotalTime) {
  std::FILE* file = std::tmpfile();
  ProgressLine progress(5, ProgressMode::Always, file);
  progress.update(1);  // the first update always draws
  progress.update(5);
  progress.finish();
  const std::string text = contentsOf(file);
  std::fclose(file);
  EXPECT_EQ(text.rfind("\rframe 1/5", 0), 0u) << text;
  EXPECT_NE(text.find("\rframe 5/5"), std::string::npos) << text;
  EXPECT_NE(text.find("done in 0:00"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
}

}  // namespace
}  // namespace gamecam::render
