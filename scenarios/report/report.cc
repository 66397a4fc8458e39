#include "scenarios/report/report.h"
#include "scenarios/report/trial_plots.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "scenarios/report/gnuplot.h"
#include "scenarios/report/tune_csv.h"
#include "scenarios/setup/green_box_setup.h"
#include "scenarios/trials/green_box_trial_json.h"
#include "scenarios/report/overlay_drawing.h"
#include "scenarios/experiments/statistics.h"
#include "sim/json_fields.h"
#include "sim/check.h"
#include "sim/frame_io.h"

namespace seeksim::scenarios {
namespace fs = std::filesystem;

namespace {

nlohmann::json ReadJson(const fs::path& p) { return json::ReadOrderedFile(p.string()); }

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::string Num(double v, int digits = 3) {
  char s[64];
  std::snprintf(s, sizeof s, "%.*f", digits, v);
  return s;
}

class Page {
 public:
  Page(fs::path dir) : dir_(std::move(dir)), images_(dir_ / "report") { fs::create_directories(images_); }
  // The path of a new image and its link from the page.
  std::string Image(const std::string& name) { return (images_ / name).string(); }
  void Section(const std::string& title) {
    html_ << "<h2>" << Escape(title) << "</h2>\n";
    sections_.push_back(title);
  }
  void Para(const std::string& text) { html_ << "<p>" << Escape(text) << "</p>\n"; }
  void Table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows) {
    html_ << "<table><tr>";
    for (const auto& h : head) html_ << "<th>" << Escape(h) << "</th>";
    html_ << "</tr>\n";
    for (const auto& r : rows) {
      html_ << "<tr>";
      for (const auto& c : r) html_ << "<td>" << Escape(c) << "</td>";
      html_ << "</tr>\n";
    }
    html_ << "</table>\n";
  }
  void Show(const std::string& path, const std::string& caption) {
    SEEKSIM_THROW_UNLESS(fs::is_regular_file(path), "report: image '" << path << "' was not written");
    html_ << "<figure><img src=\"" << fs::relative(path, dir_).string() << "\" alt=\"" << Escape(caption)
          << "\"><figcaption>" << Escape(caption) << "</figcaption></figure>\n";
    shown_.push_back(path);
  }
  ReportResult Write() {
    SEEKSIM_THROW_UNLESS(!sections_.empty(), "report: '" << dir_.string()
                                                        << "' holds no trial_NNNN.json, tune.csv, table3.json or robustness.json");
    std::ostringstream page;
    page << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>seeksim report: " << Escape(dir_.string())
         << "</title>\n<style>body{font-family:sans-serif;max-width:1000px;margin:2em auto}table{border-collapse:collapse}"
            "td,th{border:1px solid #999;padding:2px 8px;text-align:right}img{max-width:100%}</style></head><body>\n"
         << "<h1>seeksim report</h1>\n<p>" << Escape(dir_.string()) << "</p>\n"
         << html_.str() << "</body></html>\n";
    const std::string path = (dir_ / "report.html").string();
    sim::WriteTextAtomically(page.str(), path);
    return {path, shown_, sections_};
  }

 private:
  fs::path dir_, images_;
  std::ostringstream html_;
  std::vector<std::string> sections_, shown_;
};

void WriteColumn(const std::string& path, const std::vector<double>& values) {
  std::ostringstream os;
  for (double v : values) os << v << "\n";
  sim::WriteTextAtomically(os.str(), path);
}

// The search path of one trial over a rendered top view of the workspace with the box where it was.
void DrawSearchPath(const GreenBoxTrial& t, GreenBoxScene& scene, const std::string& png) {
  ApplyGreenBoxLayout(scene, t.layout);
  sim::RenderOptions r;
  r.width = 800;
  r.height = 600;
  r.labels = false;
  const sim::RgbdFrame frame = scene.renderer->Render(*scene.world, "top", r);
  cv::Mat image;
  cv::cvtColor(frame.rgb, image, cv::COLOR_RGB2BGR);
  int k = 0;
  std::optional<cv::Point> previous;
  for (const planner::SearchStep& s : t.result.steps) {
    ++k;
    const cv::Scalar colour = s.outcome == planner::RegionOutcome::kFound      ? cv::Scalar(0, 200, 0)
                              : s.outcome == planner::RegionOutcome::kRejected ? cv::Scalar(60, 60, 220)
                              : s.outcome == planner::RegionOutcome::kLikely   ? cv::Scalar(0, 200, 255)
                                                                               : cv::Scalar(200, 200, 200);
    const Eigen::Vector3d c(s.region.centre.x(), s.region.centre.y(), 0.001);
    const Eigen::Vector3d h(s.region.half.x(), s.region.half.y(), 0);
    const auto a = ProjectToImage(frame, c - h), b = ProjectToImage(frame, c + h);
    const auto centre = ProjectToImage(frame, c);
    if (a && b) cv::rectangle(image, *a, *b, colour, 2);
    if (centre) {
      if (previous) cv::arrowedLine(image, *previous, *centre, cv::Scalar(255, 255, 255), 1, cv::LINE_AA, 0, 0.05);
      Label(image, std::to_string(k), *centre + cv::Point(-6, 6), cv::Scalar(255, 255, 255), 0.6);
      previous = centre;
    }
  }
  if (t.result.location) {
    if (const auto p = ProjectToImage(frame, t.result.location->centre_B)) cv::drawMarker(image, *p, cv::Scalar(255, 0, 255), cv::MARKER_CROSS, 24, 2);
  }
  char caption[160];
  std::snprintf(caption, sizeof caption, "trial %d: %s, %d snapshots%s", t.index, t.present ? "box present" : "no box",
                t.result.snapshots, t.success ? "" : "  FAIL");
  Label(image, caption, cv::Point(10, 24), cv::Scalar(255, 255, 255), 0.7);
  sim::WriteImageAtomically(image, png);
}

void TrialsSection(Page& page, const std::vector<fs::path>& files, int path_trials) {
  std::vector<GreenBoxTrial> trials;
  for (const fs::path& f : files) trials.push_back(TrialFromJson(ReadJson(f), f.string()));
  std::vector<double> snapshots, errors;
  int present = 0, success = 0, failed_runs = 0;
  for (const GreenBoxTrial& t : trials) {
    snapshots.push_back(t.result.snapshots);
    if (t.present && t.result.location && t.error.empty()) errors.push_back(t.error_mm);
    present += t.present;
    success += t.success;
    failed_runs += !t.error.empty();
  }
  page.Section("Green-box search: " + std::to_string(trials.size()) + " trials");
  page.Table({"trials", "with the box", "success rate", "snapshots, median", "snapshots, worst", "error mm, median",
              "error mm, p95", "trials ended by an error"},
             {{std::to_string(trials.size()), std::to_string(present), Num(double(success) / trials.size()),
               Num(Median(snapshots), 1), Num(*std::max_element(snapshots.begin(), snapshots.end()), 0),
               Num(Quantile(errors, 0.5), 2), Num(Quantile(errors, 0.95), 2), std::to_string(failed_runs)}});
  const std::string data = page.Image("snapshots.dat");
  WriteColumn(data, snapshots);
  const std::string hist = page.Image("snapshots_histogram.png");
  RunGnuplot("set title 'Snapshots per trial'\nset xlabel 'snapshots'\nset ylabel 'trials'\nset style fill solid 0.6\n"
             "set boxwidth 0.8\nset offsets 1,1,0.5,0\nset yrange [0:*]\nset grid ytics\nbin(x)=floor(x+0.5)\nplot '" + data +
                 "' using (bin($1)):(1.0) smooth frequency with boxes lc rgb '#3060c0' notitle\n",
             hist);
  fs::remove(data);
  page.Show(hist, "snapshot counts per trial (seed 001 reports 15 median, 21 worst with the box)");
  if (!errors.empty()) {
    std::sort(errors.begin(), errors.end());
    std::ostringstream cdf;
    for (size_t i = 0; i < errors.size(); ++i) cdf << errors[i] << " " << (i + 1.0) / errors.size() << "\n";
    const std::string cdf_data = page.Image("errors.dat");
    sim::WriteTextAtomically(cdf.str(), cdf_data);
    const std::string png = page.Image("error_cdf.png");
    RunGnuplot("set title 'Localization error, cumulative'\nset xlabel 'error (mm)'\nset ylabel 'fraction of trials'\n"
               "set yrange [0:1.02]\nset grid\nplot '" + cdf_data + "' using 1:2 with steps lw 2 notitle\n",
               png);
    fs::remove(cdf_data);
    page.Show(png, "cumulative distribution of the localization error of found boxes");
  }
  GreenBoxScene scene = GreenBoxScene::Load();
  for (int i = 0; i < std::min<int>(path_trials, trials.size()); ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "search_path_%04d.png", trials[i].index);
    const std::string png = page.Image(name);
    DrawSearchPath(trials[i], scene, png);
    page.Show(png, "search path of trial " + std::to_string(trials[i].index) +
                       ": regions in the order looked at (green FOUND, yellow LIKELY, red REJECTED, grey UNKNOWN), "
                       "magenta cross = estimate");
  }
}

void TuneSection(Page& page, const fs::path& csv) {
  const TuneCsv t = ParseTuneCsv(sim::ReadTextFile(csv.string(), "tune CSV"), csv.string());
  const int snapshots = t.Column("snapshots_mean"), error = t.Column("error_mm_median"), success = t.Column("success_rate"),
            pareto = t.Column("pareto");
  std::vector<std::vector<std::string>> rows;
  bool any_finite = false;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    if (t.rows[r][pareto - 1] == "1") rows.push_back(t.rows[r]);
    any_finite = any_finite || t.Finite(r, {snapshots, error, success});
  }
  const std::vector<std::string>& columns = t.columns;
  page.Section("Tuning: the Pareto front");
  page.Table(columns, rows);
  if (!any_finite) {
    page.Para("No sweep point has a finite snapshot count, error and success rate (no box was found), so there is no plot.");
    return;
  }
  const std::string png = page.Image("pareto.png");
  std::ostringstream gp;
  gp << "set datafile separator ','\nset title 'Sweep points: snapshots against error (colour: success rate)'\n"
     << "set xlabel 'snapshots per trial'\nset ylabel 'localization error, median (mm)'\nset grid\nset cbrange [0:1]\n"
     << "set cblabel 'success rate'\nplot '" << csv.string() << "' every ::1 using " << snapshots << ":" << error << ":"
     << success << " with points pt 7 ps 1.5 palette title 'points', '' every ::1 using ($" << pareto << "==1?$"
     << snapshots << ":1/0):" << error << " with points pt 6 ps 2.5 lw 2 lc rgb 'black' title 'Pareto front'\n";
  RunGnuplot(gp.str(), png);
  page.Show(png, "every sweep point; the front is circled");
}

void Table3Section(Page& page, const nlohmann::json& j) {
  page.Section("Table III: constraint-checking orders");
  std::vector<std::vector<std::string>> rows;
  std::ostringstream data;
  int k = 0;
  for (const auto& [label, row] : j.items()) {
    if (!row.is_object() || !row.contains("greedy_ms")) continue;
    rows.push_back({label, Num(row.value("random_ms", 0.0), 4), Num(row.value("sampling_ms", 0.0), 4),
                    Num(row.value("greedy_ms", 0.0), 4), Num(row.value("optimal_ms", 0.0), 4),
                    Num(row.value("precision", 0.0)), Num(row.value("recall", 0.0))});
    data << k++ << " \"" << label << "\" " << row.value("random_ms", 0.0) << " " << row.value("sampling_ms", 0.0) << " "
         << row.value("greedy_ms", 0.0) << " " << row.value("optimal_ms", 0.0) << "\n";
  }
  page.Table({"target", "random ms", "sampling ms", "greedy (A2) ms", "optimal ms", "precision", "recall"}, rows);
  const std::string dat = page.Image("table3.dat"), png = page.Image("table3.png");
  sim::WriteTextAtomically(data.str(), dat);
  RunGnuplot("set title 'Checking time per frame by order'\nset ylabel 'ms per frame'\nset logscale y\n"
             "set style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.7\nset grid ytics\n"
             "plot '" + dat + "' using 3:xtic(2) title 'random', '' using 4 title 'sampling', '' using 5 title 'greedy (A2)', "
             "'' using 6 title 'optimal'\n",
             png);
  fs::remove(dat);
  page.Show(png, "seed 000 Table III, measured here");
}

void RobustnessSection(Page& page, const fs::path& dir, const nlohmann::json& j) {
  page.Section("Robustness: " + j.value("scenario", std::string("?")));
  std::vector<std::vector<std::string>> rows;
  for (const auto& f : j.at("faults")) {
    for (const auto& l : f.at("levels")) {
      rows.push_back({f.at("fault"), Num(l.at("level"), 3), Num(l.at("success_rate")), Num(l.at("snapshots_mean"), 2),
                      Num(l.at("error_mm_median"), 2), std::to_string(l.at("trial_errors").get<int>()),
                      std::to_string(l.at("lost_views").get<int>())});
    }
  }
  page.Table({"fault", "level", "success", "snapshots", "error mm", "trial errors", "lost views"}, rows);
  if (fs::is_regular_file(dir / "robustness.png")) page.Show((dir / "robustness.png").string(), "success against fault level");
}

}  // namespace

ReportResult WriteReport(const ReportOptions& o, std::ostream& progress) {
  const fs::path dir(o.run_dir);
  SEEKSIM_THROW_UNLESS(fs::is_directory(dir), "report: '" << o.run_dir << "' is not a directory");
  Page page(dir);
  std::vector<fs::path> trials;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("trial_", 0) == 0 && e.path().extension() == ".json") trials.push_back(e.path());
  }
  std::sort(trials.begin(), trials.end());
  // Each section's line once it is drawn: a section that fails says so alone.
  if (!trials.empty()) {
    TrialsSection(page, trials, o.path_trials);
    progress << "report: " << trials.size() << " trials\n";
  }
  if (fs::is_regular_file(dir / "tune.csv")) {
    TuneSection(page, dir / "tune.csv");
    progress << "report: tune.csv\n";
  }
  if (fs::is_regular_file(dir / "table3.json")) {
    Table3Section(page, ReadJson(dir / "table3.json"));
    progress << "report: table3.json\n";
  }
  if (fs::is_regular_file(dir / "robustness.json")) {
    RobustnessSection(page, dir, ReadJson(dir / "robustness.json"));
    progress << "report: robustness.json\n";
  }
  return page.Write();
}

}  // namespace seeksim::scenarios
