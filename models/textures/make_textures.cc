// Writes the printed faces of the green box and of the printed look-alike (models/textures/*.png).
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

bool Write(const std::string& path, const cv::Mat& image) {
  if (cv::imwrite(path, image)) return true;
  std::fprintf(stderr, "make_textures: cannot write %s\n", path.c_str());
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  const bool ok = Write(dir + "/green_box_face.png", GreenBoxFace()) &&
                  Write(dir + "/lookalike_printed_face.png", PrintedLookalikeFace());
  return ok ? 0 : 1;
}
