// The catalogue of bad inputs (docs/robustness.md): each test feeds one kind of bad frame or
// file and checks the documented behaviour: a clear error naming the file and the reason, an
// empty detection instead of a crash, and the rest of the data still loaded. Rows already
// covered by dataset_test.cpp are referenced in the catalogue, not repeated here.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "deck/detector.hpp"
#include "deck/io/dataset.hpp"
#include "deck/io/image_io.hpp"
#include "synth_frames.hpp"
#include "test_support.hpp"

namespace deck {
namespace {
namespace fs = std::filesystem;

constexpr const char* kHeader =
    "Filename\tHasTarget\tTargetCenterX\tTargetCenterY\tTargetWidth\tTargetHeight\tTargetAngle\n";

bool Contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

class BadInputs : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("deck_robustness_" + std::to_string(getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(root_, fs::perms::owner_all, fs::perm_options::add, ec);
    for (auto& e : fs::recursive_directory_iterator(root_, ec))
      fs::permissions(e.path(), fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(root_, ec);
  }
  static std::string Bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  static void Write(const fs::path& p, const std::string& bytes) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << bytes;
  }
  fs::path Jpeg(const fs::path& p, const cv::Mat& img) {
    fs::create_directories(p.parent_path());
    EXPECT_TRUE(cv::imwrite(p.string(), img));
    return p;
  }
  fs::path root_;
};

// A detection on a degenerate view: no crash, nothing found or a usable ellipse.
void ExpectSane(const DeckDetection& d) {
  if (!d.found) return;
  EXPECT_TRUE(d.ellipse.IsValid());
  EXPECT_GE(d.confidence, 0.0);
  EXPECT_LE(d.confidence, 1.0);
}

TEST_F(BadInputs, TruncatedJpegAtEveryTenthIsAnErrorOrAGrayImage) {
  const std::vector<cv::Mat> frames = test::SynthFrames(1, 21);
  ASSERT_EQ(frames.size(), 1u);
  const std::string bytes = Bytes(Jpeg(root_ / "full.jpg", frames[0]));
  DeckDetector detector;
  for (int tenth = 0; tenth < 10; ++tenth) {
    const fs::path p = root_ / ("cut" + std::to_string(tenth) + ".jpg");
    Write(p, bytes.substr(0, bytes.size() * tenth / 10));
    cv::Mat gray;
    const Status s = LoadGray(p.string(), &gray);
    if (s.ok()) {  // libjpeg fills the missing rows with grey: the frame is still usable
      EXPECT_EQ(gray.type(), CV_8UC1);
      EXPECT_EQ(gray.size(), frames[0].size());
      ExpectSane(detector.Detect(ViewOf(gray)));
    } else {
      EXPECT_TRUE(Contains(s.message(), p.string())) << s.message();
      EXPECT_TRUE(Contains(s.message(), tenth == 0 ? "empty file" : "not a readable image"))
          << s.message();
    }
  }
}

TEST_F(BadInputs, NonImageFilesAreErrorsNamingTheFile) {
  Write(root_ / "binary.jpg", std::string("\x00\x01\x02\xff\xd8\xff\x00", 7));  // JPEG magic only
  Write(root_ / "text.png", "hello\n");
  Write(root_ / "pdf.jpg", "%PDF-1.4\n%\xe2\xe3\xcf\xd3\n1 0 obj\n");
  fs::create_directories(root_ / "folder.jpg");
  for (const char* n : {"binary.jpg", "text.png", "pdf.jpg", "folder.jpg", "absent.jpg"}) {
    cv::Mat gray;
    const Status s = LoadGray((root_ / n).string(), &gray);
    EXPECT_FALSE(s.ok()) << n;
    EXPECT_TRUE(Contains(s.message(), (root_ / n).string())) << s.message();
  }
  // A FIFO named like a frame must not block the reader.
  const fs::path fifo = root_ / "fifo.jpg";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  cv::Mat gray;
  const Status s = LoadGray(fifo.string(), &gray);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s.message(), fifo.string())) << s.message();
}

TEST_F(BadInputs, TinyEmptyAndHugeImages) {
  cv::Mat gray;
  Status s = ToGray(cv::Mat(), "empty", &gray);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s.message(), "empty: empty image (0x0)")) << s.message();
  // 1x1 and one-row/one-column images load and give no detection.
  DeckDetector detector;
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(640, 1), cv::Size(1, 360)}) {
    const fs::path p =
        root_ / ("s" + std::to_string(size.width) + "x" + std::to_string(size.height) + ".png");
    ASSERT_TRUE(cv::imwrite(p.string(), cv::Mat(size, CV_8UC1, cv::Scalar(200))));
    ASSERT_TRUE(LoadGray(p.string(), &gray).ok()) << p;
    const DeckDetection d = detector.Detect(ViewOf(gray));
    EXPECT_FALSE(d.found) << p;
    EXPECT_FALSE(detector.Detect(ViewOf(gray), RectI{0, 0, 1, 1}).found) << p;
  }
  // Larger than kMaxImageSide: rejected with the size in the message (a 1-row file is cheap).
  const fs::path wide = root_ / "wide.png";
  ASSERT_TRUE(cv::imwrite(wide.string(), cv::Mat(1, kMaxImageSide + 1, CV_8UC1, cv::Scalar(0))));
  s = LoadGray(wide.string(), &gray);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s.message(), "wide.png: image is 16385x1, larger than")) << s.message();
  // A large but accepted frame (4096x2160, 4K): detection runs and returns.
  const cv::Mat big(2160, 4096, CV_8UC1, cv::Scalar(128));
  ExpectSane(detector.Detect(ViewOf(big)));
}

TEST_F(BadInputs, PixelFormatsBeyondEightBitGrayAreConvertedOrRejectedByRule) {
  cv::Mat gray;
  // 16-bit: file and in-memory (dataset_test covers the 16-bit PNG file too).
  Status s = ToGray(cv::Mat(4, 4, CV_16UC1, cv::Scalar(1000)), "deep", &gray);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s.message(), "deep: unsupported pixel depth (16-bit)")) << s.message();
  // Float: an in-memory 32-bit and 64-bit image and a float TIFF file.
  for (int type : {CV_32FC1, CV_64FC1, CV_32FC3}) {
    s = ToGray(cv::Mat(4, 4, type, cv::Scalar::all(0.5)), "float", &gray);
    EXPECT_FALSE(s.ok());
    EXPECT_TRUE(Contains(s.message(), "floating point")) << s.message();
  }
  const fs::path tif = root_ / "float.tif";
  if (cv::imwrite(tif.string(), cv::Mat(4, 4, CV_32FC1, cv::Scalar(0.5)))) {
    s = LoadGray(tif.string(), &gray);
    EXPECT_FALSE(s.ok());
    EXPECT_TRUE(Contains(s.message(), tif.string() + ": unsupported pixel depth")) << s.message();
  }
  // Signed 8-bit and 2-channel: rejected, never guessed.
  s = ToGray(cv::Mat(4, 4, CV_8SC1, cv::Scalar(1)), "signed", &gray);
  EXPECT_FALSE(s.ok());
  s = ToGray(cv::Mat(4, 4, CV_8UC2, cv::Scalar(1, 2)), "two", &gray);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s.message(), "two: unsupported number of channels (2)")) << s.message();
  // Colour (BGR) and BGRA: converted with the luma weights.
  const fs::path bgr = Jpeg(root_ / "colour.png", cv::Mat(6, 6, CV_8UC3, cv::Scalar(0, 0, 255)));
  ASSERT_TRUE(LoadGray(bgr.string(), &gray).ok());
  ASSERT_EQ(gray.type(), CV_8UC1);
  EXPECT_EQ(gray.at<std::uint8_t>(0, 0), 76);  // 0.299 * 255
  const fs::path bgra = root_ / "alpha.png";
  ASSERT_TRUE(cv::imwrite(bgra.string(), cv::Mat(6, 6, CV_8UC4, cv::Scalar(255, 0, 0, 0))));
  ASSERT_TRUE(LoadGray(bgra.string(), &gray).ok());
  EXPECT_EQ(gray.at<std::uint8_t>(0, 0), 29);  // 0.114 * 255, alpha ignored
}

TEST_F(BadInputs, DetectorSurvivesDegenerateViewsAndRois) {
  DeckDetector detector;
  const std::vector<cv::Mat> frames = test::SynthFrames(2, 23);
  ASSERT_EQ(frames.size(), 2u);
  const ImageView v = ViewOf(frames[0]);
  EXPECT_FALSE(detector.Detect(ImageView()).found);
  EXPECT_FALSE(detector.Detect(ImageView(nullptr, 640, 360, 640)).found);
  EXPECT_FALSE(detector.Detect(ImageView(v.data, 0, 360, v.stride_bytes)).found);
  EXPECT_FALSE(detector.Detect(ImageView(v.data, 640, -5, v.stride_bytes)).found);
  const int big = std::numeric_limits<int>::max();
  const int small = std::numeric_limits<int>::min();
  for (const RectI roi :
       {RectI{0, 0, 0, 0}, RectI{-100, -100, 50, 50}, RectI{700, 400, 50, 50},
        RectI{-10, -10, 10000, 10000}, RectI{639, 359, 1, 1}, RectI{100, 100, -50, 80},
        RectI{big, big, big, big}, RectI{small, small, big, big}, RectI{small, 0, big, 360},
        RectI{0, 0, big, big}}) {
    ExpectSane(detector.Detect(v, roi));
  }
  // Constant, saturated and checkerboard frames: nothing found.
  for (int value : {0, 255}) {
    const cv::Mat flat(360, 640, CV_8UC1, cv::Scalar(value));
    EXPECT_FALSE(detector.Detect(ViewOf(flat)).found);
  }
  cv::Mat checker(360, 640, CV_8UC1);
  for (int y = 0; y < checker.rows; ++y)
    for (int x = 0; x < checker.cols; ++x) checker.at<std::uint8_t>(y, x) = ((x ^ y) & 1) * 255;
  ExpectSane(detector.Detect(ViewOf(checker)));
  // A view into a larger buffer (stride > width) gives the same answer as a packed copy.
  cv::Mat padded(360, 700, CV_8UC1, cv::Scalar(17));
  frames[0].copyTo(padded(cv::Rect(0, 0, 640, 360)));
  const DeckDetection a = detector.Detect(ViewOf(frames[0]));
  const DeckDetection b = detector.Detect(ImageView(padded.data, 640, 360, padded.step));
  EXPECT_EQ(a.found, b.found);
  if (a.found && b.found) {
    EXPECT_EQ(a.ellipse.cx, b.ellipse.cx);
    EXPECT_EQ(a.ellipse.a, b.ellipse.a);
  }
}

TEST_F(BadInputs, AnnotationEdgeRowsAreReportedAndTheRestLoaded) {
  std::vector<Problem> problems;
  const std::string text = std::string(kHeader) +
                           "a.jpg\t1\tinf\t10\t5\t6\t0\n"         // 2: inf
                           "b.jpg\t1\t10\t10\t5\t1e999\t0\n"      // 3: overflow
                           "c.jpg\t1\t10\t10\t0\t6\t0\n"          // 4: zero width
                           "d.jpg\t1\t10\t10\t5\t6\t0\t\t\t\n"    // 5: trailing tabs: ok
                           "\n"                                   // 6: blank
                           "e.jpg 1 10 10 5 6 0\r\n"              // 7: spaces, CRLF: ok
                           "f.jpg\t-0\t0\t0\t0\t0\t0\n"           // 8: -0 is a negative
                           "g.jpg\t1\t-1\t-1\t-1\t-1\t-1\n"       // 9: unannotated
                           "h.jpg\t1\t-1\t-1\t-1\t-1\t0\n"        // 10: half -1: bad size
                           + std::string(100000, 'x') + "\t1\n";  // 11: huge line
  const auto rows = ParseAnnotations(text, "edge.txt", &problems);
  std::vector<std::string> names;
  for (const auto& r : rows) names.push_back(r.name);
  EXPECT_EQ(names, (std::vector<std::string>{"d.jpg", "e.jpg", "f.jpg", "g.jpg"}));
  std::vector<int> lines;
  for (const auto& p : problems) {
    lines.push_back(p.line);
    EXPECT_EQ(p.file, "edge.txt");
  }
  EXPECT_EQ(lines, (std::vector<int>{2, 3, 4, 10, 11}));
  // No header, binary junk and an empty file: rows or problems, never a crash.
  problems.clear();
  EXPECT_EQ(ParseAnnotations("x.jpg\t0\t0\t0\t0\t0\t0\n", "nohdr.txt", &problems).size(), 1u);
  EXPECT_TRUE(ParseAnnotations("", "empty.txt", &problems).empty());
  EXPECT_TRUE(ParseAnnotations(std::string("\0\xff\xfe\n\0", 5), "bin.txt", &problems).empty());
}

TEST_F(BadInputs, AnnotationFileThatIsAFolderOrEmpty) {
  const fs::path seq = root_ / "seq";
  Jpeg(seq / "frame1.jpg", cv::Mat(36, 64, CV_8UC3, cv::Scalar(90, 90, 90)));
  fs::create_directories(seq / kAnnotationFile);  // a folder where the file should be
  Dataset d;
  const Status s = LoadDataset({seq.string()}, &d);
  // Either the sequence fails with a message naming ground_truth.txt, or it loads and the
  // problem list says why the image has no annotation; never a silent empty ground truth.
  std::string all = s.message();
  for (const auto& p : d.problems) all += "\n" + p.ToString();
  EXPECT_TRUE(Contains(all, kAnnotationFile)) << all;
  // An empty ground_truth.txt: every image is reported as having no row.
  const fs::path seq2 = root_ / "seq2";
  Jpeg(seq2 / "frame1.jpg", cv::Mat(36, 64, CV_8UC3, cv::Scalar(90, 90, 90)));
  Write(seq2 / kAnnotationFile, "");
  ASSERT_TRUE(LoadDataset({seq2.string()}, &d).ok());
  ASSERT_EQ(d.problems.size(), 1u);
  EXPECT_TRUE(Contains(d.problems[0].message, "has no row")) << d.problems[0].ToString();
}

// Runs `check` where a mode-000 folder is really unreadable: in this process when it has no
// CAP_DAC_OVERRIDE, else (root, as in CI) in a child that first drops to user/group nobody.
// Returns the check's result; a child that cannot drop privileges fails the test.
int RunWithoutDacOverride(const fs::path& locked, int (*check)(const fs::path& root),
                          const fs::path& root) {
  if (access(locked.c_str(), R_OK) != 0) return check(root);
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    if (setgid(65534) != 0 || setuid(65534) != 0) _exit(90);
    if (access(locked.c_str(), R_OK) == 0) _exit(91);  // still readable: cannot test
    _exit(check(root));
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return 92;
  return WEXITSTATUS(status);
}

// 0 when loading the locked sequence fails with a message naming it.
int CheckLockedSequence(const fs::path& root) {
  const fs::path seq = root / "locked";
  Dataset d;
  const Status s = LoadDataset({seq.string()}, &d);
  if (s.ok()) return 1;
  if (!Contains(s.message(), seq.string())) return 2;
  if (!Contains(s.message(), "cannot read folder")) return 3;
  return 0;
}

// 0 when a folder of sequences loads the readable one and reports the locked one.
int CheckLockedSubSequence(const fs::path& root) {
  Dataset d;
  if (!LoadDataset({root.string()}, &d).ok()) return 1;
  if (d.sequences.size() != 1u || d.sequences[0].name != "s1") return 2;
  for (const Problem& p : d.problems)
    if (Contains(p.file, "s2") && Contains(p.message, "cannot read folder")) return 0;
  return 3;  // skipped without saying so
}

TEST_F(BadInputs, UnreadableFolderIsAnErrorNamingIt) {
  const fs::path seq = root_ / "locked";
  Jpeg(seq / "frame1.jpg", cv::Mat(36, 64, CV_8UC3, cv::Scalar(90, 90, 90)));
  fs::permissions(root_, fs::perms::owner_all | fs::perms::others_exec | fs::perms::group_exec);
  ASSERT_EQ(chmod(seq.c_str(), 0), 0);
  EXPECT_EQ(RunWithoutDacOverride(seq, &CheckLockedSequence, root_), 0)
      << "1: loaded, 2: message does not name the folder, 3: wrong message, 9x: could not "
         "drop privileges";
  chmod(seq.c_str(), 0755);
}

TEST_F(BadInputs, UnreadableSequenceInAFolderOfSequencesIsSkippedWithAProblem) {
  Jpeg(root_ / "s1" / "a.jpg", cv::Mat(36, 64, CV_8UC3, cv::Scalar(90, 90, 90)));
  Jpeg(root_ / "s2" / "b.jpg", cv::Mat(36, 64, CV_8UC3, cv::Scalar(90, 90, 90)));
  fs::permissions(root_, fs::perms::owner_all | fs::perms::others_read | fs::perms::others_exec |
                             fs::perms::group_read | fs::perms::group_exec);
  fs::permissions(root_ / "s1",
                  fs::perms::owner_all | fs::perms::others_read | fs::perms::others_exec);
  ASSERT_EQ(chmod((root_ / "s2").c_str(), 0), 0);
  EXPECT_EQ(RunWithoutDacOverride(root_ / "s2", &CheckLockedSubSequence, root_), 0);
  chmod((root_ / "s2").c_str(), 0755);
}

// Writes `frames` MJPG frames of 64x48 to path (false when the encoder is missing).
bool WriteAvi(const fs::path& path, int frames) {
  cv::VideoWriter w(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0,
                    cv::Size(64, 48), false);
  if (!w.isOpened()) return false;
  for (int i = 0; i < frames; ++i) w.write(cv::Mat(48, 64, CV_8UC1, cv::Scalar(i * 8)));
  return true;
}

TEST_F(BadInputs, VideoThatEndsEarlyStopsCleanlyWithAMessage) {
  const fs::path full = root_ / "full.avi";
  ASSERT_TRUE(WriteAvi(full, 30)) << "OpenCV cannot write MJPG AVI here";
  VideoReader reader;
  ASSERT_TRUE(reader.Open(full.string()).ok());
  cv::Mat gray;
  int n = 0;
  while (reader.Next(&gray)) ++n;
  EXPECT_EQ(n, 30);
  EXPECT_TRUE(reader.error().empty()) << reader.error();
  // Cut at 40%, 70% and 95%. OpenCV's AVI readers need the index at the end of the file, so a
  // cut file may not open at all: then the message names it. When it opens, fewer frames
  // decode, each one 8-bit gray, and the early end is reported when the count was announced.
  const std::string bytes = Bytes(full);
  int opened = 0;
  for (int pct : {40, 70, 95}) {
    const fs::path cut = root_ / ("cut" + std::to_string(pct) + ".avi");
    Write(cut, bytes.substr(0, bytes.size() * pct / 100));
    const Status s = reader.Open(cut.string());
    if (!s.ok()) {
      EXPECT_TRUE(Contains(s.message(), cut.string())) << s.message();
      std::cout << "  cut at " << pct << "%: " << s.message() << "\n";
      continue;
    }
    ++opened;
    n = 0;
    while (reader.Next(&gray)) {
      EXPECT_EQ(gray.type(), CV_8UC1);
      ++n;
    }
    std::cout << "  cut at " << pct << "%: " << n << " frames of " << reader.announced_frames()
              << " announced; error: '" << reader.error() << "'\n";
    EXPECT_LT(n, 30) << pct;
    EXPECT_GE(reader.announced_frames(), 0);
    if (reader.announced_frames() > n) {
      EXPECT_TRUE(Contains(reader.error(), cut.string() + ": video ended early")) << reader.error();
    }
  }
  RecordProperty("cut_videos_opened", opened);
  EXPECT_GE(opened, 1) << "no cut video opened: the early-end path was not exercised";
  // Only the header: opening fails or yields no frame, with the file named.
  const fs::path stub = root_ / "stub.avi";
  Write(stub, bytes.substr(0, 64));
  const Status s = reader.Open(stub.string());
  if (s.ok()) {
    EXPECT_FALSE(reader.Next(&gray));
  } else {
    EXPECT_TRUE(Contains(s.message(), stub.string())) << s.message();
  }
  // Not a video at all, and a missing file.
  Write(root_ / "text.avi", "not a video");
  const Status t = reader.Open((root_ / "text.avi").string());
  if (t.ok()) {
    EXPECT_FALSE(reader.Next(&gray));
  }
  const Status m = reader.Open((root_ / "absent.avi").string());
  EXPECT_FALSE(m.ok());
  EXPECT_TRUE(Contains(m.message(), "absent.avi: no such file")) << m.message();
}

// Regression input found by fuzz_video (fuzz/regressions/video/): the AVI header announces a
// frame count FFmpeg reports as -9.2e18; casting it to int was undefined behaviour.
TEST_F(BadInputs, VideoWithAnAbsurdFrameCountIsReadWithoutUndefinedBehaviour) {
  const fs::path p =
      fs::path(test::SourceDir()) / "fuzz/regressions/video/frame_count_overflow.avi";
  ASSERT_TRUE(fs::exists(p)) << p;
  VideoReader reader;
  if (!reader.Open(p.string()).ok()) return;
  cv::Mat gray;
  for (int i = 0; i < 16 && reader.Next(&gray); ++i) {
  }
  EXPECT_GE(reader.announced_frames(), 0);
  EXPECT_TRUE(std::isfinite(reader.fps()));
}

}  // namespace
}  // namespace deck
