#include "scenarios/trials/segmentation_scoring.h"

#include <gtest/gtest.h>

#include <cmath>

namespace seeksim::scenarios {
namespace {

// A 10x10 frame: rows 0-5 the table (label 1), rows 6-9 columns 0-4 object 2 (label 20-21), the
// rest object 3 (label 30); the top-left pixel has no depth.
struct Frame {
  cv::Mat depth = cv::Mat(10, 10, CV_32FC1, cv::Scalar(1.0f));
  cv::Mat labels = cv::Mat(10, 10, CV_32SC1, cv::Scalar(1));
  Frame() {
    labels(cv::Rect(0, 6, 5, 4)).setTo(20);
    labels.at<int>(9, 0) = 21;
    labels(cv::Rect(5, 6, 5, 4)).setTo(30);
    depth.at<float>(0, 0) = NAN;
    labels.at<int>(0, 0) = 0;
  }
};

TEST(SegmentationScoring, TableAndObjectIouAndCoverage) {
  const Frame f;
  cv::Mat segments(10, 10, CV_32SC1, cv::Scalar(-1));
  segments(cv::Rect(0, 0, 10, 5)).setTo(0);   // 50 px of the table's 59: IoU 50/59
  segments(cv::Rect(0, 6, 5, 4)).setTo(1);    // object 2 exactly
  segments(cv::Rect(5, 6, 3, 4)).setTo(2);    // 12 of object 3's 20 px
  const SegmentationScore s = ScoreSegmentation(segments, f.depth, f.labels);
  EXPECT_EQ(s.segments, 3);
  EXPECT_NEAR(s.coverage, 81.0 / 99, 1e-12);  // the invalid pixel counts neither way
  ASSERT_TRUE(s.table_iou.has_value());
  EXPECT_NEAR(*s.table_iou, 49.0 / 60, 1e-12);  // pixel (0,0) is unlabelled: 49 shared of 59 + 50 - 49
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_DOUBLE_EQ(s.objects[0].best_iou, 1.0);
  EXPECT_DOUBLE_EQ(s.objects[1].best_iou, 12.0 / 20);
  EXPECT_DOUBLE_EQ(*s.object_iou_median, 0.8);
  EXPECT_FALSE(ScoreSegmentation(segments, f.depth, cv::Mat()).table_iou.has_value());
}

TEST(SegmentationScoring, DetectionsCountOncePerObject) {
  const Frame f;
  auto mask = [](cv::Rect r) {
    cv::Mat m(10, 10, CV_8UC1, cv::Scalar(0));
    m(r).setTo(255);
    return m;
  };
  // Object 2 twice (the second is no new object), the table, and half of object 3.
  const DetectionScore s = ScoreDetections({mask({0, 6, 5, 4}), mask({0, 7, 4, 3}), mask({0, 0, 4, 4}), mask({4, 6, 4, 4})},
                                          f.labels, 0.5, 10);
  EXPECT_EQ(s.objects, 2);
  EXPECT_EQ(s.detections, 4);
  EXPECT_EQ(s.true_detections, 2);  // the first mask on object 2, the last (12 of 16 px) on object 3
  EXPECT_DOUBLE_EQ(s.recall(), 1.0);
  EXPECT_DOUBLE_EQ(s.precision(), 0.5);
}

}  // namespace
}  // namespace seeksim::scenarios
