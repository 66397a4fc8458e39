// Writes the printed faces of the green box and of the printed look-alike, and the floors a scenario's
// world may lay (wood, carpet, lino, patterned tiles) (models/textures/*.png).
// The PNGs are committed; run this only to change them (it is not part of the build):
//   g++ -O2 models/textures/make_textures.cc -o /tmp/make_textures $(pkg-config --cflags --libs opencv4)
//   /tmp/make_textures models/textures
// Both are drawn in one green family so that the colour sensor cannot tell them apart: the box's
// print (a wordmark, a logo, a band of small type and bars) is what its shape and texture sensors
// learn; the look-alike carries other words and stripes.
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <vector>
#include <cmath>

namespace {

cv::Scalar Rgb(double r, double g, double b) { return cv::Scalar(b * 255, g * 255, r * 255); }  // OpenCV is BGR

cv::Mat GreenBoxFace() {
  cv::Mat f(512, 512, CV_8UC3, Rgb(0.12, 0.62, 0.18));
  const cv::Scalar dark = Rgb(0.03, 0.30, 0.07), mid = Rgb(0.07, 0.45, 0.11);
  cv::rectangle(f, {0, 0}, {511, 70}, mid, cv::FILLED);                       // top band
  cv::putText(f, "SEEKSIM", {36, 190}, cv::FONT_HERSHEY_DUPLEX, 3.2, dark, 12, cv::LINE_AA);
  cv::circle(f, {400, 330}, 70, dark, 14, cv::LINE_AA);                       // logo: a ring with a cross
  cv::line(f, {350, 330}, {450, 330}, dark, 12, cv::LINE_AA);
  cv::line(f, {400, 280}, {400, 380}, dark, 12, cv::LINE_AA);
  cv::putText(f, "box 12 x 8 x 5", {36, 270}, cv::FONT_HERSHEY_SIMPLEX, 1.2, dark, 4, cv::LINE_AA);
  cv::putText(f, "seed 001", {36, 330}, cv::FONT_HERSHEY_SIMPLEX, 1.2, dark, 4, cv::LINE_AA);
  cv::putText(f, "N 42", {36, 395}, cv::FONT_HERSHEY_TRIPLEX, 1.6, dark, 5, cv::LINE_AA);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> width(3, 12);
  for (int x = 36; x < 300;) {                                                 // bars
    const int w = width(rng);
    cv::rectangle(f, {x, 430}, {x + w, 490}, dark, cv::FILLED);
    x += w + width(rng);
  }
  cv::rectangle(f, {4, 4}, {507, 507}, dark, 6);
  return f;
}

cv::Mat PrintedLookalikeFace() {
  cv::Mat f(512, 512, CV_8UC3, Rgb(0.22, 0.66, 0.12));
  const cv::Scalar dark = Rgb(0.10, 0.38, 0.05);
  for (int y = 0; y < 512; y += 64) cv::rectangle(f, {0, y}, {511, y + 24}, Rgb(0.16, 0.54, 0.09), cv::FILLED);
  cv::putText(f, "GREEN", {40, 230}, cv::FONT_HERSHEY_COMPLEX, 3.0, dark, 10, cv::LINE_AA);
  cv::putText(f, "TEA", {120, 360}, cv::FONT_HERSHEY_COMPLEX, 3.0, dark, 10, cv::LINE_AA);
  cv::ellipse(f, {256, 440}, {180, 40}, 0, 0, 360, dark, 8, cv::LINE_AA);
  return f;
}

// Smooth noise in [0, 1]: uniform noise at `cell` px, resized up with cubic interpolation.
cv::Mat SmoothNoise(std::mt19937& rng, int size, int cell) {
  cv::Mat coarse(size / cell + 3, size / cell + 3, CV_32FC1), fine;
  std::uniform_real_distribution<float> u(0, 1);
  for (int y = 0; y < coarse.rows; ++y) {
    for (int x = 0; x < coarse.cols; ++x) coarse.at<float>(y, x) = u(rng);
  }
  cv::resize(coarse, fine, cv::Size(coarse.cols * cell, coarse.rows * cell), 0, 0, cv::INTER_CUBIC);
  return fine(cv::Rect(cell, cell, size, size)).clone();
}

// Oak planks 64 px wide (6.4 cm at the floors' 1 mm a pixel), each its own shade, with grain and seams.
cv::Mat WoodFloor() {
  constexpr int kSize = 256;
  std::mt19937 rng(11);
  const cv::Mat grain = SmoothNoise(rng, kSize, 4), knots = SmoothNoise(rng, kSize, 32);
  cv::Mat f(kSize, kSize, CV_8UC3);
  std::uniform_real_distribution<double> shade(0.85, 1.1);
  double plank[4];
  for (double& p : plank) p = shade(rng);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const int p = x / 64;
      const double rings = 0.5 + 0.5 * std::sin(0.35 * x + 6 * knots.at<float>(y, x) + 0.02 * y);
      const double v = plank[p] * (0.78 + 0.12 * rings + 0.1 * grain.at<float>(y, x / 4 * 4)) * ((x % 64) < 2 ? 0.55 : 1.0);
      f.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(90 * v), cv::saturate_cast<uchar>(140 * v), cv::saturate_cast<uchar>(185 * v));
    }
  }
  return f;
}

// A loop-pile carpet: blue-grey, speckled at the pixel and mottled at a few centimetres.
cv::Mat CarpetFloor() {
  constexpr int kSize = 256;
  std::mt19937 rng(12);
  const cv::Mat mottle = SmoothNoise(rng, kSize, 24);
  std::uniform_real_distribution<double> speckle(-1, 1);
  cv::Mat f(kSize, kSize, CV_8UC3);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const double v = 0.8 + 0.15 * mottle.at<float>(y, x) + 0.12 * speckle(rng);
      f.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(120 * v), cv::saturate_cast<uchar>(98 * v), cv::saturate_cast<uchar>(92 * v));
    }
  }
  return f;
}

// Linoleum: a light grey-beige sheet with low-contrast marbling and a seam.
cv::Mat LinoFloor() {
  constexpr int kSize = 256;
  std::mt19937 rng(13);
  const cv::Mat a = SmoothNoise(rng, kSize, 48), b = SmoothNoise(rng, kSize, 12);
  cv::Mat f(kSize, kSize, CV_8UC3);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const double vein = std::abs(std::sin(8 * a.at<float>(y, x) + 3 * b.at<float>(y, x)));
      const double v = (0.9 + 0.06 * vein + 0.04 * b.at<float>(y, x)) * (y < 2 ? 0.8 : 1.0);
      f.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(170 * v), cv::saturate_cast<uchar>(185 * v), cv::saturate_cast<uchar>(192 * v));
    }
  }
  return f;
}

// Patterned vinyl tiles: a terracotta and cream diamond pattern with dark grout.
cv::Mat PatternFloor() {
  constexpr int kSize = 256;
  cv::Mat f(kSize, kSize, CV_8UC3, Rgb(0.86, 0.82, 0.72));
  const cv::Scalar terracotta = Rgb(0.70, 0.36, 0.24), grout = Rgb(0.35, 0.33, 0.30);
  for (int cy = 0; cy <= kSize; cy += 128) {
    for (int cx = 0; cx <= kSize; cx += 128) {
      const std::vector<cv::Point> diamond = {{cx, cy - 52}, {cx + 52, cy}, {cx, cy + 52}, {cx - 52, cy}};
      cv::fillConvexPoly(f, diamond, terracotta, cv::LINE_AA);
    }
  }
  for (int i = 0; i <= kSize; i += 128) {
    cv::line(f, {i, 0}, {i, kSize}, grout, 3);
    cv::line(f, {0, i}, {kSize, i}, grout, 3);
  }
  return f;
}

bool Write(const std::string& path, const cv::Mat& image) {
  if (cv::imwrite(path, image)) return true;
  std::fprintf(stderr, "make_textures: cannot write %s\n", path.c_str());
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  const bool ok = Write(dir + "/green_box_face.png", GreenBoxFace()) &&
                  Write(dir + "/lookalike_printed_face.png", PrintedLookalikeFace()) && Write(dir + "/floor_wood.png", WoodFloor()) &&
                  Write(dir + "/floor_carpet.png", CarpetFloor()) && Write(dir + "/floor_lino.png", LinoFloor()) &&
                  Write(dir + "/floor_pattern.png", PatternFloor());
  return ok ? 0 : 1;
}
