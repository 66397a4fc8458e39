#pragma once
// Seed 001's texture sensor (section 4.1.3), made to tell this box from
// others of its colour and size: the blob's top face, located by the fitted
// box pose, is rectified by a homography to the template's face (a straight
// view of it, 1 px per mm) and compared with matchTemplate, normalized
// correlation with a few pixels of slack, against the five template views
// (either half turn, since the fit cannot tell). Each template is first
// blurred to the resolution the camera saw the face at. Both are compared
// high-passed (minus a Gaussian blur of `highpass_sigma_px`): shading across
// a plain tin's top or a lit box's face is not print. Given the blob's mask,
// the correlation runs over the part of the face it shows (the high pass by
// normalized convolution over that part), so a box partly under a bench is
// judged by its print that shows. Score: the best correlation, clamped to
// [0, 1]; a plain-coloured face scores near 0. Where too little of the face
// shows there is no score: no print to judge is not a wrong print.

#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace seeksim::detector::fusion {

struct TextureOptions {
  int slack_px = 6;             // shift tolerated between the rectified face and a template (face pixels)
  double highpass_sigma_px = 4;  // face pixels
  double min_visible = 0.3;      // fraction of the face that must show for a score
};

// The image's quadrilateral `corners_px` (top face, in order around it) warped onto a `face`-sized image.
cv::Mat RectifyFace(const cv::Mat& image, const std::array<cv::Point2d, 4>& corners_px, cv::Size face);

class TextureSensor {
 public:
  // Templates: grey rectified top faces, all one size (the canonical face).
  explicit TextureSensor(const std::vector<cv::Mat>& faces_grey, const TextureOptions& options = {});
  // `corners_px`: the top face's corners in `grey`, from the fitted pose. `visible`: an 8-bit mask, the
  // size of `grey`, of where the box shows (its blob, holes filled), or empty (all of the face): the
  // correlation then runs over the visible part of the face alone, so a box partly hidden by an
  // occluder is judged by the print that shows. Less than `min_visible` of the face visible: none.
  std::optional<double> Score(const cv::Mat& grey, const std::array<cv::Point2d, 4>& corners_px, const cv::Mat& visible = cv::Mat()) const;
  cv::Size face_size() const { return face_; }

 private:
  TextureOptions options_;
  std::vector<cv::Mat> faces_;  // each template and its half turn
  cv::Size face_;
};

}  // namespace seeksim::detector::fusion
