#include "deck/io/dataset.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "deck/io/image_io.hpp"

namespace deck {
namespace {
namespace fs = std::filesystem;

const char* kHeader =
    "Filename\tHasTarget\tTargetCenterX\tTargetCenterY\tTargetWidth\tTargetHeight\tTargetAngle\n";

bool HasProblem(const std::vector<Problem>& ps, int line, const std::string& needle) {
  for (const auto& p : ps)
    if (p.line == line && p.message.find(needle) != std::string::npos) return true;
  return false;
}

TEST(Annotations, ParsesPositivesNegativesAndUnannotated) {
  std::vector<Problem> problems;
  const std::string text = std::string(kHeader) +
                           "frame0001.jpg\t0\t0.000\t0.000\t0.000\t0.000\t0.000\n"
                           "frame0002.jpg\t1\t586.985\t84.834\t87.237\t90.701\t27.473\n"
                           "frame0003.jpg\t1\t-1.000\t-1.000\t-1.000\t-1.000\t-1.000\n"
                           "frame0004.jpg\t1\t-40.5\t400.0\t100.0\t80.0\t10.0\r\n";
  const auto rows = ParseAnnotations(text, "gt.txt", &problems);
  EXPECT_TRUE(problems.empty());
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].truth, Truth::kNegative);
  EXPECT_EQ(rows[1].truth, Truth::kPositive);
  EXPECT_DOUBLE_EQ(rows[1].ellipse.cx, 586.985);
  EXPECT_DOUBLE_EQ(rows[1].ellipse.width, 87.237);
  EXPECT_EQ(rows[1].line, 3);
  EXPECT_EQ(rows[2].truth, Truth::kUnannotated);
  // Centre outside the image is valid; width > height is normalised (swap, +90 degrees).
  EXPECT_EQ(rows[3].truth, Truth::kPositive);
  EXPECT_DOUBLE_EQ(rows[3].ellipse.cx, -40.5);
  EXPECT_DOUBLE_EQ(rows[3].ellipse.width, 80.0);
  EXPECT_DOUBLE_EQ(rows[3].ellipse.height, 100.0);
  EXPECT_DOUBLE_EQ(rows[3].ellipse.angle_deg, 100.0);
}

TEST(Annotations, BadRowsAreReportedWithTheirLineAndSkipped) {
  std::vector<Problem> problems;
  const std::string text = std::string(kHeader) +
                           "a.jpg\t1\t10\t10\t5\n"            // 2: missing columns
                           "b.jpg\t1\t10\t10\t5\t6\t0\t99\n"  // 3: extra column
                           "c.jpg\t1\tnan\t10\t5\t6\t0\n"     // 4: NaN
                           "d.jpg\t1\t10\t10\t-5\t6\t0\n"     // 5: negative size
                           "e.jpg\t2\t10\t10\t5\t6\t0\n"      // 6: HasTarget 2
                           "f.jpg\t1\t10\t10\t5\t6\t0\n"      // 7: ok
                           "f.jpg\t0\t0\t0\t0\t0\t0\n"        // 8: duplicate
                           "g.jpg\t1\t1x0\t10\t5\t6\t0\n";    // 9: not a number
  const auto rows = ParseAnnotations(text, "gt.txt", &problems);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].name, "f.jpg");
  EXPECT_EQ(rows[0].truth, Truth::kPositive);
  EXPECT_TRUE(HasProblem(problems, 2, "expected 7 columns"));
  EXPECT_TRUE(HasProblem(problems, 3, "found 8"));
  EXPECT_TRUE(HasProblem(problems, 4, "not finite"));
  EXPECT_TRUE(HasProblem(problems, 5, "positive TargetWidth"));
  EXPECT_TRUE(HasProblem(problems, 6, "HasTarget must be 0 or 1"));
  EXPECT_TRUE(HasProblem(problems, 8, "duplicate"));
  EXPECT_TRUE(HasProblem(problems, 9, "not a number"));
  EXPECT_EQ(problems.size(), 7u);
  for (const auto& p : problems) EXPECT_EQ(p.file, "gt.txt");
}

TEST(Annotations, MissingFileIsAnErrorNamingIt) {
  std::vector<FrameEntry> rows;
  std::vector<Problem> problems;
  const Status s = ReadAnnotations("/nonexistent/ground_truth.txt", &rows, &problems);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/nonexistent/ground_truth.txt"), std::string::npos);
}

class DatasetFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ =
        fs::temp_directory_path() /
        ("deck_dataset_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  void Image(const fs::path& p) {
    fs::create_directories(p.parent_path());
    ASSERT_TRUE(cv::imwrite(p.string(), cv::Mat(36, 64, CV_8UC3, cv::Scalar(90, 90, 90))));
  }
  void Text(const fs::path& p, const std::string& t) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << t;
  }
  fs::path root_;
};

TEST_F(DatasetFolder, SequenceWithAnnotationsInNaturalOrder) {
  const fs::path seq = root_ / "seqA";
  for (const char* n : {"frame10.jpg", "frame2.jpg", "frame1.jpg", "extra.jpg"}) Image(seq / n);
  Text(seq / kAnnotationFile, std::string(kHeader) +
                                  "frame1.jpg\t0\t0\t0\t0\t0\t0\n"
                                  "frame2.jpg\t1\t30\t20\t10\t12\t5\n"
                                  "frame10.jpg\t1\t-1\t-1\t-1\t-1\t-1\n"
                                  "missing.jpg\t1\t30\t20\t10\t12\t5\n");
  Dataset d;
  ASSERT_TRUE(LoadDataset({seq.string()}, &d).ok());
  ASSERT_EQ(d.sequences.size(), 1u);
  const Sequence& s = d.sequences[0];
  EXPECT_EQ(s.name, "seqA");
  EXPECT_TRUE(s.annotated);
  ASSERT_EQ(s.frames.size(), 3u);
  EXPECT_EQ(s.frames[0].name, "frame1.jpg");
  EXPECT_EQ(s.frames[1].name, "frame2.jpg");
  EXPECT_EQ(s.frames[2].name, "frame10.jpg");
  EXPECT_EQ(s.frames[2].truth, Truth::kUnannotated);
  // The image without a row and the row without an image are both reported.
  bool extra = false, missing = false;
  for (const auto& p : d.problems) {
    extra |= p.file.find("extra.jpg") != std::string::npos;
    missing |= p.message.find("missing.jpg") != std::string::npos && p.line == 5;
  }
  EXPECT_TRUE(extra);
  EXPECT_TRUE(missing);
}

// Each sequence carries its own problems, as the dataset does (the Python load_sequence and
// load_dataset return the same kind of result).
TEST_F(DatasetFolder, SequenceKeepsItsOwnProblems) {
  const fs::path seq = root_ / "seqB";
  Image(seq / "a.jpg");
  Image(seq / "b.jpg");
  Text(seq / kAnnotationFile, std::string(kHeader) + "a.jpg\t0\t0\t0\t0\t0\t0\nbad row\n");
  Sequence s;
  std::vector<Problem> all;
  ASSERT_TRUE(LoadSequence(seq.string(), &s, &all).ok());
  ASSERT_EQ(s.problems.size(), 2u);  // the bad row, and b.jpg without a row
  EXPECT_EQ(all.size(), 2u);
  EXPECT_TRUE(HasProblem(s.problems, 3, "expected 7 columns"));
  ASSERT_TRUE(LoadSequence(seq.string(), &s, nullptr).ok());
  EXPECT_EQ(s.problems.size(), 2u);
}

// Issue #12: `run` on a folder with a ground_truth.txt dropped the frames it does not list and
// warned about every listed frame that is missing. Without annotations every image is a frame.
TEST_F(DatasetFolder, IgnoringAnnotationsGivesEveryImageAndNoProblem) {
  const fs::path seq = root_ / "seqC";
  for (const char* n : {"f1.jpg", "f2.jpg", "f3.jpg"}) Image(seq / n);
  Text(seq / kAnnotationFile,
       std::string(kHeader) + "f2.jpg\t0\t0\t0\t0\t0\t0\n" + "gone.jpg\t0\t0\t0\t0\t0\t0\n");
  Dataset with, without;
  ASSERT_TRUE(LoadDataset({seq.string()}, &with).ok());
  EXPECT_EQ(with.sequences[0].frames.size(), 1u);
  EXPECT_EQ(with.problems.size(), 3u);
  LoadOptions o;
  o.annotations = false;
  ASSERT_TRUE(LoadDataset({seq.string()}, &without, o).ok());
  ASSERT_EQ(without.sequences.size(), 1u);
  EXPECT_FALSE(without.sequences[0].annotated);
  EXPECT_EQ(without.sequences[0].frames.size(), 3u);
  EXPECT_TRUE(without.problems.empty());
  for (const FrameEntry& f : without.sequences[0].frames) EXPECT_EQ(f.truth, Truth::kNone);
  // A folder holding only a ground_truth.txt is not a sequence without annotations.
  Text(root_ / "only_gt" / kAnnotationFile, kHeader);
  EXPECT_FALSE(LoadDataset({(root_ / "only_gt").string()}, &without, o).ok());
}

TEST_F(DatasetFolder, FolderOfSequencesAndPlainFolders) {
  Image(root_ / "s10" / "a.png");
  Image(root_ / "s2" / "b.png");
  Text(root_ / "s2" / kAnnotationFile, std::string(kHeader) + "b.png\t0\t0\t0\t0\t0\t0\n");
  fs::create_directories(root_ / "empty");
  Dataset d;
  ASSERT_TRUE(LoadDataset({root_.string()}, &d).ok());
  ASSERT_EQ(d.sequences.size(), 2u);
  EXPECT_EQ(d.sequences[0].name, "s2");
  EXPECT_TRUE(d.sequences[0].annotated);
  EXPECT_EQ(d.sequences[1].name, "s10");
  EXPECT_FALSE(d.sequences[1].annotated);
  EXPECT_EQ(d.sequences[1].frames[0].truth, Truth::kNone);
}

TEST_F(DatasetFolder, EmptyAndMissingFoldersAreClearErrors) {
  fs::create_directories(root_ / "nothing");
  Dataset d;
  Status s = LoadDataset({(root_ / "nothing").string()}, &d);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("no images found"), std::string::npos);
  s = LoadDataset({(root_ / "absent").string()}, &d);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("absent"), std::string::npos);
}

TEST_F(DatasetFolder, BadImagesGiveMessagesNamingTheFile) {
  cv::Mat gray;
  Text(root_ / "zero.jpg", "");
  Status s = LoadGray((root_ / "zero.jpg").string(), &gray);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("zero.jpg: empty file"), std::string::npos);
  Text(root_ / "text.jpg", "this is not a jpeg");
  s = LoadGray((root_ / "text.jpg").string(), &gray);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("not a readable image"), std::string::npos);
  // A truncated JPEG: OpenCV decodes what it can or fails; either way no crash and, on
  // failure, a message naming the file.
  Image(root_ / "ok.jpg");
  std::ifstream in(root_ / "ok.jpg", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Text(root_ / "trunc.jpg", bytes.substr(0, bytes.size() / 3));
  s = LoadGray((root_ / "trunc.jpg").string(), &gray);
  if (!s.ok()) {
    EXPECT_NE(s.message().find("trunc.jpg"), std::string::npos);
  }
  ASSERT_TRUE(
      cv::imwrite((root_ / "deep.png").string(), cv::Mat(8, 8, CV_16UC1, cv::Scalar(1000))));
  s = LoadGray((root_ / "deep.png").string(), &gray);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("16-bit"), std::string::npos);
  ASSERT_TRUE(cv::imwrite((root_ / "rgba.png").string(),
                          cv::Mat(8, 8, CV_8UC4, cv::Scalar(10, 20, 30, 255))));
  ASSERT_TRUE(LoadGray((root_ / "rgba.png").string(), &gray).ok());
  EXPECT_EQ(gray.type(), CV_8UC1);
}

}  // namespace
}  // namespace deck
