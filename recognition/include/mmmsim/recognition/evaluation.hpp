#pragma once
// Accuracy and confusion matrix of a model on a labelled set, as JSON and as a PNG (OpenCV).
// (The HTML report that embeds the PNG is written by `mmmsim recognize eval`, with validate's
// HTML helpers.)
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mmmsim/recognition/recognizer.hpp"

namespace mmmsim::recognition {

struct EvaluatedMotion {
  std::string source, truth;
  Recognition result;
};

struct Evaluation {
  std::vector<std::string> classes;        ///< rows (truth) and columns (predicted): the union of both, sorted
  std::vector<std::vector<int>> confusion; ///< [truth][predicted]
  std::vector<EvaluatedMotion> motions;
  double accuracy() const;
  int correct() const;
};

/// Recognises every motion and tallies the confusion matrix.
Evaluation evaluate(const Recognizer& recognizer, const std::vector<LabelledMotion>& motions);

nlohmann::json evaluationJson(const Evaluation& evaluation);
/// The confusion matrix as a PNG image (row-normalised colours, counts written in the cells).
std::vector<unsigned char> confusionPng(const Evaluation& evaluation, const std::string& title);

}  // namespace mmmsim::recognition
