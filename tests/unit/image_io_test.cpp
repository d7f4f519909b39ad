// deck/io/image_io.hpp: decoding to grey by rule, decoder warnings counted and named (libjpeg,
// FFmpeg), the video reader on FFmpeg (frames, time stamps, refused forged streams).
#include "deck/io/image_io.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "deck/io/dataset.hpp"
#include "synth_frames.hpp"
#include "test_support.hpp"

namespace deck {
namespace {
namespace fs = std::filesystem;

bool Contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

class ImageIo : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("deck_image_io_" + std::to_string(getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  static std::string Bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  static void Write(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
  }
  // A synthesized 640x360 deck frame, as a colour JPEG (three equal channels, like MBZIRC's).
  std::string JpegBytes() {
    const cv::Mat gray = test::SynthFrames(1, 5)[0];
    cv::Mat bgr;
    cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
    std::vector<uchar> buf;
    EXPECT_TRUE(cv::imencode(".jpg", bgr, buf));
    return std::string(buf.begin(), buf.end());
  }
  fs::path root_;
};

// The old path: OpenCV's decoder, then the luma rule.
cv::Mat OpenCvGray(const std::string& bytes) {
  const cv::Mat buf(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
  const cv::Mat d = cv::imdecode(buf, cv::IMREAD_UNCHANGED);
  cv::Mat g;
  if (d.channels() == 3)
    cv::cvtColor(d, g, cv::COLOR_BGR2GRAY);
  else
    g = d;
  return g;
}

TEST_F(ImageIo, CleanJpegGivesOpenCvsPixelsAndNoWarning) {
  const std::string bytes = JpegBytes();
  Write(root_ / "ok.jpg", bytes);
  cv::Mat gray;
  DecodeReport r;
  ASSERT_TRUE(LoadGray((root_ / "ok.jpg").string(), &gray, &r).ok());
  EXPECT_EQ(r.error, FrameError::kNone);
  EXPECT_EQ(r.warnings, 0);
  EXPECT_TRUE(r.message.empty()) << r.message;
  const cv::Mat ref = OpenCvGray(bytes);
  ASSERT_EQ(gray.size(), ref.size());
  EXPECT_EQ(cv::norm(gray, ref, cv::NORM_INF), 0.0);
  // A one-component (grey) JPEG decodes to grey directly, as OpenCV does.
  std::vector<uchar> buf;
  ASSERT_TRUE(cv::imencode(".jpg", test::SynthFrames(1, 6)[0], buf));
  const std::string g(buf.begin(), buf.end());
  ASSERT_TRUE(DecodeGray(buf.data(), buf.size(), "grey.jpg", &gray, &r).ok());
  EXPECT_EQ(cv::norm(gray, OpenCvGray(g), cv::NORM_INF), 0.0);
}

// Issue #12: a truncated JPEG decoded silently and read as "no deck".
TEST_F(ImageIo, TruncatedJpegIsReportedAsTruncatedWithTheFileName) {
  const std::string bytes = JpegBytes();
  const fs::path p = root_ / "cut.jpg";
  Write(p, bytes.substr(0, bytes.size() * 6 / 10));
  cv::Mat gray;
  DecodeReport r;
  testing::internal::CaptureStderr();
  const Status s = LoadGray(p.string(), &gray, &r);
  const std::string printed = testing::internal::GetCapturedStderr();
  ASSERT_TRUE(s.ok()) << s.message();  // the decoded part is usable
  EXPECT_EQ(gray.size(), cv::Size(640, 360));
  EXPECT_EQ(r.error, FrameError::kTruncated);
  EXPECT_GE(r.warnings, 1);
  EXPECT_TRUE(Contains(r.message, p.string() + ": Premature end of JPEG file")) << r.message;
  EXPECT_TRUE(printed.empty()) << "libjpeg printed: " << printed;
  EXPECT_STREQ(ToString(r.error), "truncated");
}

// Issue #12: libjpeg's "Corrupt JPEG data" went to stderr without the file's name.
TEST_F(ImageIo, CorruptJpegIsCountedAndNamedNotPrinted) {
  std::string bytes = JpegBytes();
  const size_t sos = bytes.find("\xff\xda");
  ASSERT_NE(sos, std::string::npos);
  bytes.insert(sos, std::string("\x01\x02\x03\x04", 4));  // junk between two markers
  const fs::path p = root_ / "junk.jpg";
  Write(p, bytes);
  cv::Mat gray;
  DecodeReport r;
  testing::internal::CaptureStderr();
  const Status s = LoadGray(p.string(), &gray, &r);
  const std::string printed = testing::internal::GetCapturedStderr();
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(r.error, FrameError::kCorrupt);
  EXPECT_EQ(r.warnings, 1);
  EXPECT_TRUE(Contains(r.message,
                       p.string() + ": Corrupt JPEG data: 4 extraneous bytes before marker 0xda"))
      << r.message;
  EXPECT_TRUE(printed.empty()) << "libjpeg printed: " << printed;
}

TEST_F(ImageIo, ErrorsCarryTheirKind) {
  cv::Mat gray;
  DecodeReport r;
  Write(root_ / "text.jpg", "not an image");
  EXPECT_FALSE(LoadGray((root_ / "text.jpg").string(), &gray, &r).ok());
  EXPECT_EQ(r.error, FrameError::kUnreadable);
  EXPECT_TRUE(Contains(r.message, "text.jpg: not a readable image")) << r.message;
  // JPEG magic, then garbage: libjpeg's error, named.
  Write(root_ / "magic.jpg", std::string("\xff\xd8\xff\xe0garbage", 11));
  EXPECT_FALSE(LoadGray((root_ / "magic.jpg").string(), &gray, &r).ok());
  EXPECT_EQ(r.error, FrameError::kUnreadable);
  EXPECT_TRUE(Contains(r.message, "magic.jpg: not a readable image (libjpeg: ")) << r.message;
  ASSERT_TRUE(cv::imwrite((root_ / "deep.png").string(), cv::Mat(8, 8, CV_16UC1, cv::Scalar(9))));
  EXPECT_FALSE(LoadGray((root_ / "deep.png").string(), &gray, &r).ok());
  EXPECT_EQ(r.error, FrameError::kUnsupported);
  EXPECT_STREQ(ToString(r.error), "unsupported");
  EXPECT_FALSE(LoadGray((root_ / "absent.jpg").string(), &gray, &r).ok());
  EXPECT_EQ(r.error, FrameError::kUnreadable);
  EXPECT_TRUE(HasPixels(FrameError::kCorrupt));
  EXPECT_FALSE(HasPixels(FrameError::kUnsupported));
}

// PNG, BMP, TIFF and PNM reach OpenCV's decoders; anything else is refused before OpenCV
// tries its other decoders (GDCM's DICOM reader aborted the process on the fuzz finding in
// fuzz/regressions/image, bytes with "DICM" near offset 128).
TEST_F(ImageIo, OnlyKnownFormatsReachOpenCvAndOthersAreRefusedByName) {
  const cv::Mat img = test::SynthFrames(1, 7)[0];
  for (const char* ext : {".png", ".bmp", ".tiff", ".pgm"}) {
    std::vector<uchar> buf;
    ASSERT_TRUE(cv::imencode(ext, img, buf)) << ext;
    cv::Mat gray;
    DecodeReport r;
    ASSERT_TRUE(DecodeGray(buf.data(), buf.size(), std::string("frame") + ext, &gray, &r).ok())
        << ext << ": " << r.message;
    EXPECT_EQ(cv::norm(gray, img, cv::NORM_INF), 0.0) << ext;
  }
  std::string dicom(128, '\0');
  dicom += "DICM";
  dicom += std::string(64, '\x0b');
  std::string finding = "\xff\x10\xc4\xb5\xff\xd8";
  finding += std::string(119, '\x0b') + "DICM";
  for (const std::string& bytes : {dicom, finding}) {
    cv::Mat gray;
    DecodeReport r;
    const Status s = DecodeGray(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(),
                                "scan.dcm", &gray, &r);
    EXPECT_FALSE(s.ok());
    EXPECT_EQ(r.error, FrameError::kUnreadable);
    EXPECT_TRUE(Contains(s.message(), "scan.dcm: not a readable image (not a JPEG, PNG, BMP"))
        << s.message();
  }
  // A PNG signature followed by DICOM's marker goes to the PNG decoder, which fails cleanly.
  std::vector<uchar> png;
  ASSERT_TRUE(cv::imencode(".png", img, png));
  ASSERT_GT(png.size(), 140u);
  std::copy_n("DICM", 4, png.begin() + 128);
  cv::Mat gray;
  DecodeReport r;
  const Status s = DecodeGray(png.data(), png.size(), "forged.png", &gray, &r);
  if (!s.ok()) {
    EXPECT_TRUE(Contains(s.message(), "forged.png")) << s.message();
  }
}

// A JPEG header claiming a frame beyond kMaxImageSide is refused before any pixel buffer.
TEST_F(ImageIo, JpegLargerThanTheLimitIsRefusedFromItsHeader) {
  std::string bytes = JpegBytes();
  const size_t sof = bytes.find("\xff\xc0");
  ASSERT_NE(sof, std::string::npos);
  bytes[sof + 5] = '\x7f';  // height 0x7fxx = 32 k
  cv::Mat gray;
  DecodeReport r;
  EXPECT_FALSE(DecodeGray(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(),
                          "tall.jpg", &gray, &r)
                   .ok());
  EXPECT_EQ(r.error, FrameError::kUnsupported);
  EXPECT_TRUE(Contains(r.message, "tall.jpg: image is 640x")) << r.message;
}

// The libjpeg path gives OpenCV's pixels on every real frame (the detector's figures are
// measured on them).
TEST(ImageIoData, RealFramesDecodeToOpenCvsPixels) {
  DECK_REQUIRE_DATASET();
  Dataset data;
  ASSERT_TRUE(LoadDataset({test::DatasetDir()}, &data).ok());
  int n = 0;
  for (const Sequence& seq : data.sequences) {
    for (const FrameEntry& f : seq.frames) {
      std::ifstream in(f.path, std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
      cv::Mat gray;
      DecodeReport r;
      ASSERT_TRUE(LoadGray(f.path, &gray, &r).ok()) << f.path;
      EXPECT_EQ(r.error, FrameError::kNone) << r.message;
      ASSERT_EQ(cv::norm(gray, OpenCvGray(bytes), cv::NORM_INF), 0.0) << f.path;
      ++n;
    }
  }
  EXPECT_GT(n, 1000);
}

// Writes `frames` MJPG frames of 64x48 (value 8 i + 20) to path.
bool WriteAvi(const fs::path& path, int frames, double fps = 10.0) {
  cv::VideoWriter w(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps,
                    cv::Size(64, 48), false);
  if (!w.isOpened()) return false;
  for (int i = 0; i < frames; ++i) w.write(cv::Mat(48, 64, CV_8UC1, cv::Scalar(8 * i + 20)));
  return true;
}

TEST_F(ImageIo, VideoFramesComeInOrderWithTheirTimes) {
  const fs::path p = root_ / "v.avi";
  ASSERT_TRUE(WriteAvi(p, 12, 10.0));
  VideoReader reader;
  ASSERT_TRUE(reader.Open(p.string()).ok());
  EXPECT_EQ(reader.width(), 64);
  EXPECT_EQ(reader.height(), 48);
  EXPECT_NEAR(reader.fps(), 10.0, 1e-6);
  EXPECT_EQ(reader.announced_frames(), 12);
  cv::Mat gray;
  DecodeReport r;
  int n = 0;
  while (reader.Next(&gray, &r)) {
    ASSERT_EQ(gray.type(), CV_8UC1);
    ASSERT_EQ(gray.size(), cv::Size(64, 48));
    EXPECT_NEAR(cv::mean(gray)[0], 8 * n + 20, 2.0) << n;
    EXPECT_EQ(reader.frame_index(), n);
    EXPECT_NEAR(reader.frame_time_s(), 0.1 * n, 1e-6);
    EXPECT_EQ(r.error, FrameError::kNone) << r.message;
    ++n;
  }
  EXPECT_EQ(n, 12);
  EXPECT_TRUE(reader.error().empty()) << reader.error();
  for (const std::string& w : reader.warnings()) ADD_FAILURE() << w;
}

// fuzz/regressions/video/forged_mjpeg_size.avi (503 bytes): the container declares 32x34 px,
// the JPEG frames are 32x32. OpenCV 4.6's FFmpeg capture sized its BGR buffer from the decoder
// (32x32) and returned a Mat of the declared size: a heap read of 3264 bytes from 3200 (ASan,
// in cv::Mat::copyTo from VideoCapture::retrieve). The reader now refuses the stream, and
// FFmpeg's messages name the file instead of going to stderr.
TEST_F(ImageIo, ForgedMjpegWhoseFramesDoNotHaveTheDeclaredSizeIsRefused) {
  const fs::path p = fs::path(test::SourceDir()) / "fuzz/regressions/video/forged_mjpeg_size.avi";
  ASSERT_TRUE(fs::exists(p)) << p;
  VideoReader reader;
  testing::internal::CaptureStderr();
  const Status s = reader.Open(p.string());
  cv::Mat gray;
  int frames = 0;
  if (s.ok()) {
    EXPECT_EQ(reader.width(), 32);
    EXPECT_EQ(reader.height(), 34);
    while (reader.Next(&gray)) ++frames;
  }
  const std::string printed = testing::internal::GetCapturedStderr();
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(frames, 0);
  EXPECT_TRUE(Contains(reader.error(), p.string() + ": frame 0 is 32x32 but the stream declares "
                                                    "32x34 px: refused"))
      << reader.error();
  EXPECT_TRUE(printed.empty()) << "FFmpeg printed: " << printed;
  ASSERT_FALSE(reader.warnings().empty());
  for (const std::string& w : reader.warnings()) EXPECT_TRUE(Contains(w, p.string())) << w;
}

// A damaged packet in the middle of a video is reported and skipped; the frames after it read.
TEST_F(ImageIo, DamagedVideoPacketIsSkippedAndTheRestRead) {
  const fs::path p = root_ / "v.avi";
  ASSERT_TRUE(WriteAvi(p, 10));
  std::string bytes = Bytes(p);
  // The 5th frame's JPEG: its body (after SOI) replaced by junk of the same length; the AVI
  // chunk around it stays intact.
  size_t at = 0;
  for (int k = 0; k < 6; ++k) at = bytes.find("00dc", at + 1);  // the first is in the index list
  ASSERT_NE(at, std::string::npos);
  const size_t size =
      static_cast<unsigned char>(bytes[at + 4]) | (static_cast<unsigned char>(bytes[at + 5]) << 8);
  ASSERT_EQ(bytes.substr(at + 8, 2), "\xff\xd8");
  for (size_t i = at + 10; i < at + 8 + size; ++i) bytes[i] = '\x55';
  const fs::path bad = root_ / "bad.avi";
  Write(bad, bytes);
  VideoReader reader;
  ASSERT_TRUE(reader.Open(bad.string()).ok());
  cv::Mat gray;
  DecodeReport r;
  int n = 0, flagged = 0;
  testing::internal::CaptureStderr();
  while (reader.Next(&gray, &r)) {
    ++n;
    if (r.error != FrameError::kNone) {
      ++flagged;
      EXPECT_TRUE(Contains(r.message, bad.string())) << r.message;
    }
  }
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_TRUE(printed.empty()) << printed;
  // Either the packet was dropped (9 frames and a warning) or decoded with concealment.
  EXPECT_TRUE((n == 9 && !reader.warnings().empty()) || (n == 10 && flagged >= 1))
      << n << " frames, " << flagged << " flagged, " << reader.warnings().size() << " warnings, "
      << reader.error();
  for (const std::string& w : reader.warnings()) {
    EXPECT_TRUE(Contains(w, bad.string())) << w;
    std::cout << "  " << w << "\n";
  }
}

}  // namespace
}  // namespace deck
