// Writes the binary seeds of fuzz/corpus from a synthesized deck frame (64x64, seed 3):
//   build-fuzz/make_seeds fuzz/corpus
// detector/: the raw frame in fuzz_detector's layout (full frame and an ROI on the deck);
// image/: the frame as JPEG, PNG (gray and BGRA) and a 16-bit PNG; video/: a 3-frame MJPG AVI.
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "deck/synth/synthesizer.hpp"

namespace {
void Put16(std::vector<unsigned char>* b, int v) {
  b->push_back(static_cast<unsigned char>(v & 0xff));
  b->push_back(static_cast<unsigned char>((v >> 8) & 0xff));
}
bool Write(const std::string& path, const std::vector<unsigned char>& b) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  return static_cast<bool>(out);
}
bool DetectorSeed(const std::string& path, const cv::Mat& g, int rx, int ry, int rw, int rh) {
  std::vector<unsigned char> b;
  Put16(&b, g.cols);
  Put16(&b, g.rows);
  b.push_back(0);
  for (int v : {rx, ry, rw, rh}) Put16(&b, v);
  for (int y = 0; y < g.rows; ++y) b.insert(b.end(), g.ptr(y), g.ptr(y) + g.cols);
  return Write(path, b);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_seeds CORPUS_DIR\n");
    return 1;
  }
  const std::string dir = argv[1];
  deck::synth::SynthParams p;
  p.seed = 3;
  p.frames = 3;
  p.width = 64;
  p.height = 64;
  p.negative_probability = 0.0;
  p.border_cut_probability = 0.0;
  p.partial_probability = 0.0;
  p.min_ring_radius_px = 14.0;
  p.max_ring_radius_px = 24.0;
  deck::synth::Synthesizer synth(p);
  std::vector<cv::Mat> frames;
  for (int i = 0; i < p.frames; ++i) {
    deck::synth::SynthFrame f;
    synth.Render(i, &f);
    frames.push_back(f.image.clone());
  }
  const cv::Mat& g = frames[0];
  bool ok = DetectorSeed(dir + "/detector/synth64.bin", g, 0, 0, 64, 64);
  ok &= DetectorSeed(dir + "/detector/synth64_roi.bin", g, 8, 8, 48, 48);
  std::vector<unsigned char> enc;
  ok &= cv::imencode(".jpg", g, enc, {cv::IMWRITE_JPEG_QUALITY, 60}) &&
        Write(dir + "/image/synth64.jpg", enc);
  ok &= cv::imencode(".png", g, enc) && Write(dir + "/image/synth64.png", enc);
  cv::Mat bgra, deep;
  cv::cvtColor(g, bgra, cv::COLOR_GRAY2BGRA);
  ok &= cv::imencode(".png", bgra(cv::Rect(0, 0, 16, 16)), enc) &&
        Write(dir + "/image/bgra16.png", enc);
  g(cv::Rect(0, 0, 16, 16)).convertTo(deep, CV_16U, 256.0);
  ok &= cv::imencode(".png", deep, enc) && Write(dir + "/image/deep16.png", enc);
  cv::VideoWriter w(dir + "/video/synth32.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0,
                    cv::Size(32, 32), false);
  ok &= w.isOpened();
  for (const cv::Mat& f : frames) w.write(f(cv::Rect(16, 16, 32, 32)));
  w.release();
  if (!ok) std::fprintf(stderr, "make_seeds: could not write every seed under %s\n", dir.c_str());
  return ok ? 0 : 1;
}
