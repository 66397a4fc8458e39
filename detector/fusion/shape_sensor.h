#pragma once
// Seed 001's shape sensor (section 4.1.2, Algorithm 3 lines 8-14), made to
// tell this box from others of its colour and size. Two parts, the score
// outline x (0.3 + 0.7 keypoints): an outline alone, as a far box or a box
// printed otherwise gives, stays below 0.3.
//  - outline: the blob against the silhouette of the box fitted to it
//    (box_pose_fit.h), the better of two measures, each mapped onto [0, 1]:
//    intersection over union, from [iou_floor, iou_full] (a round tin or a
//    pack of bottles does not fill a box's silhouette the way the box does),
//    and support, from [support_floor, support_full]: the fraction of the
//    silhouette's boundary that the blob's outline follows. Support holds
//    where a bench hides part of the box, even one the colour of the floor
//    that nothing marks as in front: the edges that show still run along the
//    box's silhouette, a tin's touch it at four points.
//  - keypoints: ORB keypoints (SURF is not in Debian's OpenCV) in the blob,
//    matched by Hamming distance with Lowe's ratio test to those of the
//    template faces, verified geometrically: the inliers of a RANSAC
//    homography (cv::findHomography), saturating at `saturating_inliers`.
//    The homography must also map the template face onto a plausible face:
//    a convex quadrilateral of the box's aspect and of about the area the
//    fitted silhouette's top face has. A box printed otherwise, or speckle
//    around a plain tin, gives matches but no such homography.

#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <vector>

namespace seeksim::detector::fusion {

struct ShapeOptions {
  int orb_features = 1500;
  int patch_px = 15;              // ORB patch and edge threshold (template faces are small)
  double ratio = 0.85;            // Lowe's ratio test
  double ransac_px = 4.0;         // homography reprojection threshold
  int saturating_inliers = 12;    // this many inliers score 1
  double iou_floor = 0.7;         // outline: IoU at or below scores 0
  double iou_full = 0.95;         // at or above scores 1
  double support_floor = 0.2;     // outline: support at or below scores 0
  double support_full = 0.8;      // at or above scores 1 (half the box hidden along its long side: 0.5)
  double support_px = 2.0;        // a boundary point within this of the blob's outline is supported
};

class ShapeSensor {
 public:
  // Templates: grey rectified top faces of the box.
  explicit ShapeSensor(const std::vector<cv::Mat>& faces_grey, const ShapeOptions& options = {});

  struct Prepared {
    std::vector<cv::KeyPoint> keypoints;
    cv::Mat descriptors;
  };
  // ORB over the whole image, once per snapshot.
  Prepared Prepare(const cv::Mat& grey) const;

  struct Parts {
    double outline = 0, keypoints = 0;
    double iou = 0, support = 0;  // the outline's two measures, unmapped
    double score() const { return outline * (0.3 + 0.7 * keypoints); }
  };
  // `blob`: the blob's 8-bit mask within `bounds` of the image; `silhouette`: the fitted box's (image
  // pixels); `face_area_px`: the area of the fitted box's top face in the image; `hidden`: an 8-bit
  // image-sized mask of what may stand in front of the box (SilhouetteIou), or empty.
  // `outline`: the blob's outline (image pixels, every pixel along it).
  Parts Score(const Prepared& prepared, const cv::Mat& blob, const cv::Rect& bounds, const std::vector<cv::Point2d>& outline,
              const std::vector<cv::Point2d>& silhouette, double face_area_px, cv::Size image,
              const cv::Mat& hidden = cv::Mat()) const;
  // The RANSAC inliers of the best template against the keypoints inside `area` whose homography
  // maps the face onto a plausible face of about `face_area_px`; 0 when none does. The templates are
  // split between the threads; with `enough`, a thread stops once one of its templates has that many
  // (the score saturates there), and a template with no more ratio-test matches than the thread's
  // best so far is not fitted: neither changes the result up to `enough` (above it, the count may
  // depend on the split).
  int Inliers(const Prepared& prepared, const cv::Rect& area, double face_area_px,
              int enough = std::numeric_limits<int>::max()) const;

 private:
  ShapeOptions options_;
  cv::Ptr<cv::ORB> orb_;
  struct Template {
    std::vector<cv::Point2f> points;
    cv::Mat descriptors;
    cv::Size face;
  };
  bool Plausible(const cv::Mat& H, const Template& t, double face_area_px) const;
  std::vector<Template> templates_;
};

// Intersection over union of a blob (mask within `bounds`) and a convex polygon, both clipped to an
// image of `image` size (a box half out of view is judged on the half in view). Pixels of the polygon
// that `hidden` (8-bit, image-sized, or empty) marks and the blob does not cover are left out of the
// union: something else stands there (an occluder), which may hide that part of the box.
double SilhouetteIou(const cv::Mat& blob, const cv::Rect& bounds, const std::vector<cv::Point2d>& polygon, cv::Size image,
                     const cv::Mat& hidden = cv::Mat());
// The fraction of a polygon's boundary, where it lies in an image of `image` size and `hidden` (as
// above) does not cover it, that lies within `tolerance_px` of the blob's `outline` (image pixels,
// every pixel along it); 0 when less than 10 px of the boundary can be seen.
double SilhouetteSupport(const std::vector<cv::Point2d>& outline, const std::vector<cv::Point2d>& polygon, cv::Size image,
                         double tolerance_px, const cv::Mat& hidden = cv::Mat());

}  // namespace seeksim::detector::fusion
