// The progress line: redrawn on a terminal, a plain labelled line per interval into a log.
#include <algorithm>
#include <chrono>
#include "core/progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <thread>

namespace {

std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  char buf[256];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  return s;
}

}  // namespace

TEST(Progress, LogLinesAreWholeLabelledLines) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  cdem::Progress p(200.0, false, "cdem-run", f, false, 0.0);
  p.update(50.0, "step 10");
  p.update(100.0, "step 20");
  p.finish();
  const std::string s = contents(f);
  std::fclose(f);
  EXPECT_EQ(s.find('\r'), std::string::npos) << s;
  EXPECT_EQ(s.rfind("cdem-run: 25.0% step 10 ETA ", 0), 0u) << s;
  EXPECT_NE(s.find("\ncdem-run: 50.0% step 20 ETA "), std::string::npos) << s;
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 2) << s;  // one per update, none from finish()
}

TEST(Progress, LogLinesWaitForTheInterval) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  cdem::Progress p(1.0, false, "cdem-run", f, false, 3600.0);
  p.update(0.5);
  p.update(0.9);
  p.finish();
  EXPECT_EQ(contents(f), "");
  std::fclose(f);
}

TEST(Progress, TerminalRedrawsOneLine) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  cdem::Progress p(4.0, false, "cdem-run", f, true, 60.0);  // a terminal redraws every 0.25 s at most
  p.update(0.5, "w");  // at the start: not drawn
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  p.update(1.0, "x");
  p.update(2.0, "y");  // within 0.25 s of the first: not drawn
  p.finish();
  const std::string s = contents(f);
  std::fclose(f);
  EXPECT_EQ(s.rfind("\r 25.0% x ETA ", 0), 0u) << s;
  EXPECT_EQ(s.find("w"), std::string::npos) << s;
  EXPECT_EQ(s.find("y"), std::string::npos) << s;
  EXPECT_EQ(s.back(), '\n');
}

TEST(Progress, QuietPrintsNothing) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  cdem::Progress p(1.0, true, "cdem-run", f, false, 0.0);
  EXPECT_FALSE(p.active());
  p.update(0.5);
  p.finish();
  EXPECT_EQ(contents(f), "");
  std::fclose(f);
}

TEST(Progress, Durations) {
  EXPECT_EQ(cdem::format_duration(12.2), "12s");
  EXPECT_EQ(cdem::format_duration(185.0), "3m05s");
  EXPECT_EQ(cdem::format_duration(3720.0), "1h02m");
  EXPECT_EQ(cdem::format_duration(-1.0), "?");
}
