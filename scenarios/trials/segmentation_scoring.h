#pragma once
// Segmentation and detection of a captured frame scored against its per-pixel labels, in the
// convention of the Object Segmentation Database (and of ../shared/real/mosd_boxes_table): label 0 =
// no point, 1-9 = parts of the supporting table, 10k..10k+9 = object k (k >= 2). Scoring reads the
// labels; the segmentation and the detectors never do.

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace seeksim::scenarios {

struct LabelledObjectScore {
  int object = 0;          // k of the labels 10k..10k+9
  int pixels = 0;          // labelled pixels
  double best_iou = 0;     // the best-matching segment's IoU
  int best_segment = -1;
};

struct SegmentationScore {
  int segments = 0;
  double coverage = 0;                // fraction of the valid-depth pixels that some segment holds
  std::optional<double> table_iou;    // the best segment's IoU with the table's pixels (labelled frames)
  std::vector<LabelledObjectScore> objects;
  std::optional<double> object_iou_median;
};

// `segments`: CV_32SC1 at the frame's resolution, -1 = none; `depth`: the frame's depth (NaN invalid);
// `labels`: CV_32SC1 ground truth, or empty for an unlabelled frame.
SegmentationScore ScoreSegmentation(const cv::Mat& segments, const cv::Mat& depth, const cv::Mat& labels);

// Detections (each a pixel mask at the frame's resolution) against the labelled objects: a detection
// is true when at least `min_overlap` of its pixels are one object's and that object was not already
// found; recall = found objects / labelled objects, precision = true detections / detections.
struct DetectionScore {
  int detections = 0, true_detections = 0, objects = 0, found = 0;
  double precision() const { return detections ? static_cast<double>(true_detections) / detections : 1.0; }
  double recall() const { return objects ? static_cast<double>(found) / objects : 1.0; }
};
DetectionScore ScoreDetections(const std::vector<cv::Mat>& masks, const cv::Mat& labels, double min_overlap = 0.5,
                               int min_object_pixels = 500);

// The object k of a label (0 = table or none).
inline int LabelledObject(int label) { return label >= 10 ? label / 10 : 0; }

}  // namespace seeksim::scenarios
