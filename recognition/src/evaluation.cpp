// Accuracy, confusion matrix, its JSON and PNG (see evaluation.hpp).
#include "mmmsim/recognition/evaluation.hpp"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

namespace mmmsim::recognition {

int Evaluation::correct() const {
  int n = 0;
  for (const EvaluatedMotion& m : motions) n += m.truth == m.result.label;
  return n;
}

double Evaluation::accuracy() const { return motions.empty() ? 0.0 : static_cast<double>(correct()) / static_cast<double>(motions.size()); }

Evaluation evaluate(const Recognizer& recognizer, const std::vector<LabelledMotion>& motions) {
  Evaluation e;
  std::set<std::string> classes(recognizer.model().classes.begin(), recognizer.model().classes.end());
  for (const LabelledMotion& m : motions) {
    e.motions.push_back({m.source, m.label, recognizer.recognize(m.motion)});
    classes.insert(m.label);
  }
  e.classes.assign(classes.begin(), classes.end());
  const size_t n = e.classes.size();
  e.confusion.assign(n, std::vector<int>(n, 0));
  auto index = [&](const std::string& c) { return static_cast<size_t>(std::find(e.classes.begin(), e.classes.end(), c) - e.classes.begin()); };
  for (const EvaluatedMotion& m : e.motions) ++e.confusion[index(m.truth)][index(m.result.label)];
  return e;
}

nlohmann::json evaluationJson(const Evaluation& e) {
  nlohmann::ordered_json j;
  j["motions"] = e.motions.size();
  j["correct"] = e.correct();
  j["accuracy"] = e.accuracy();
  j["classes"] = e.classes;
  j["confusion"] = e.confusion;
  nlohmann::ordered_json items = nlohmann::ordered_json::array();
  for (const EvaluatedMotion& m : e.motions)
    items.push_back({{"source", m.source}, {"truth", m.truth}, {"class", m.result.label}, {"score", m.result.score},
                     {"runner_up", m.result.runner_up}, {"runner_up_score", m.result.runner_up_score}, {"nearest", m.result.nearest}});
  j["results"] = std::move(items);
  return nlohmann::json::parse(j.dump());
}

std::vector<unsigned char> confusionPng(const Evaluation& e, const std::string& title) {
  const int n = static_cast<int>(e.classes.size()), cell = 44, left = 130, top = 60, bottom = 120;
  cv::Mat img(top + n * cell + bottom, left + n * cell + 20, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  cv::putText(img, title, {10, 24}, font, 0.55, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, "rows: truth, columns: recognised", {10, 46}, font, 0.4, cv::Scalar(80, 80, 80), 1, cv::LINE_AA);
  for (int r = 0; r < n; ++r) {
    int total = 0;
    for (int c = 0; c < n; ++c) total += e.confusion[static_cast<size_t>(r)][static_cast<size_t>(c)];
    for (int c = 0; c < n; ++c) {
      const int count = e.confusion[static_cast<size_t>(r)][static_cast<size_t>(c)];
      const double share = total ? static_cast<double>(count) / total : 0.0;
      // Diagonal in green, off-diagonal in red, darker with the row share.
      const cv::Scalar colour = r == c ? cv::Scalar(255 - 140 * share, 255 - 60 * share, 255 - 140 * share)
                                       : cv::Scalar(255 - 200 * share, 255 - 200 * share, 255);
      const cv::Rect box(left + c * cell, top + r * cell, cell, cell);
      cv::rectangle(img, box, colour, cv::FILLED);
      cv::rectangle(img, box, cv::Scalar(200, 200, 200), 1);
      if (count) {
        const std::string text = std::to_string(count);
        const cv::Size size = cv::getTextSize(text, font, 0.45, 1, nullptr);
        cv::putText(img, text, {box.x + (cell - size.width) / 2, box.y + (cell + size.height) / 2}, font, 0.45, cv::Scalar(0, 0, 0), 1,
                    cv::LINE_AA);
      }
    }
    cv::putText(img, e.classes[static_cast<size_t>(r)], {6, top + r * cell + cell / 2 + 5}, font, 0.42, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  // Column labels, written vertically (rotated text image).
  for (int c = 0; c < n; ++c) {
    cv::Mat label(cell, bottom - 10, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(label, e.classes[static_cast<size_t>(c)], {4, cell / 2 + 5}, font, 0.42, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    cv::Mat rotated;
    cv::rotate(label, rotated, cv::ROTATE_90_CLOCKWISE);
    rotated.copyTo(img(cv::Rect(left + c * cell, top + n * cell + 6, rotated.cols, rotated.rows)));
  }
  std::vector<unsigned char> png;
  cv::imencode(".png", img, png);
  return png;
}

}  // namespace mmmsim::recognition
