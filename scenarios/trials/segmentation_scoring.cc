#include "scenarios/trials/segmentation_scoring.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "sim/check.h"

namespace seeksim::scenarios {

SegmentationScore ScoreSegmentation(const cv::Mat& segments, const cv::Mat& depth, const cv::Mat& labels) {
  SEEKSIM_THROW_UNLESS(segments.type() == CV_32SC1 && depth.type() == CV_32FC1 && segments.size() == depth.size(),
                       "ScoreSegmentation: segments and depth must be CV_32SC1 and CV_32FC1 of one size");
  SEEKSIM_THROW_UNLESS(labels.empty() || (labels.type() == CV_32SC1 && labels.size() == depth.size()),
                       "ScoreSegmentation: labels must be CV_32SC1 of the frame's size");
  SegmentationScore score;
  int max_segment = -1;
  long valid = 0, covered = 0;
  for (int r = 0; r < depth.rows; ++r) {
    for (int c = 0; c < depth.cols; ++c) {
      const int s = segments.at<int>(r, c);
      max_segment = std::max(max_segment, s);
      if (std::isfinite(depth.at<float>(r, c))) {
        ++valid;
        covered += s >= 0 ? 1 : 0;
      }
    }
  }
  score.segments = max_segment + 1;
  score.coverage = valid ? static_cast<double>(covered) / valid : 0;
  if (labels.empty()) return score;
  // Region 0 = the table, k >= 2 = object k; pixel counts per region, per segment, and per pair.
  std::map<int, long> region_pixels;
  std::vector<long> segment_pixels(score.segments, 0);
  std::map<std::pair<int, int>, long> both;
  for (int r = 0; r < depth.rows; ++r) {
    for (int c = 0; c < depth.cols; ++c) {
      const int l = labels.at<int>(r, c), s = segments.at<int>(r, c);
      if (s >= 0) ++segment_pixels[s];
      if (l <= 0) continue;
      const int region = LabelledObject(l);
      ++region_pixels[region];
      if (s >= 0) ++both[{region, s}];
    }
  }
  std::map<int, std::pair<double, int>> best;  // region -> (IoU, segment)
  for (const auto& [key, n] : both) {
    const auto [region, s] = key;
    const double iou = static_cast<double>(n) / (region_pixels[region] + segment_pixels[s] - n);
    if (iou > best[region].first) best[region] = {iou, s};
  }
  if (region_pixels.count(0)) score.table_iou = best.count(0) ? best[0].first : 0.0;
  std::vector<double> ious;
  for (const auto& [region, n] : region_pixels) {
    if (region == 0) continue;
    LabelledObjectScore o;
    o.object = region;
    o.pixels = static_cast<int>(n);
    if (best.count(region)) std::tie(o.best_iou, o.best_segment) = best[region];
    score.objects.push_back(o);
    ious.push_back(o.best_iou);
  }
  if (!ious.empty()) {
    std::sort(ious.begin(), ious.end());
    const size_t m = ious.size() / 2;
    score.object_iou_median = ious.size() % 2 ? ious[m] : 0.5 * (ious[m - 1] + ious[m]);
  }
  return score;
}

DetectionScore ScoreDetections(const std::vector<cv::Mat>& masks, const cv::Mat& labels, double min_overlap,
                               int min_object_pixels) {
  SEEKSIM_THROW_UNLESS(labels.type() == CV_32SC1, "ScoreDetections: labels must be CV_32SC1");
  std::map<int, long> object_pixels;
  for (int r = 0; r < labels.rows; ++r) {
    for (int c = 0; c < labels.cols; ++c) {
      if (const int k = LabelledObject(labels.at<int>(r, c)); k > 0) ++object_pixels[k];
    }
  }
  DetectionScore score;
  for (const auto& [k, n] : object_pixels) score.objects += n >= min_object_pixels ? 1 : 0;
  std::map<int, bool> found;
  for (const cv::Mat& mask : masks) {
    SEEKSIM_THROW_UNLESS(mask.type() == CV_8UC1 && mask.size() == labels.size(), "ScoreDetections: a mask must be CV_8UC1 of the labels' size");
    ++score.detections;
    std::map<int, long> overlap;
    long total = 0;
    for (int r = 0; r < mask.rows; ++r) {
      for (int c = 0; c < mask.cols; ++c) {
        if (!mask.at<unsigned char>(r, c)) continue;
        ++total;
        ++overlap[LabelledObject(labels.at<int>(r, c))];
      }
    }
    for (const auto& [k, n] : overlap) {
      if (k > 0 && object_pixels[k] >= min_object_pixels && total > 0 && n >= min_overlap * total && !found[k]) {
        found[k] = true;
        ++score.true_detections;
        ++score.found;
        break;
      }
    }
  }
  return score;
}

}  // namespace seeksim::scenarios
