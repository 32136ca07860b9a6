#pragma once
// Reading motions for recognition and directories of labelled motions.
//
// A labelled directory holds motion files and `labels.json`, an object mapping each file (path
// relative to the directory) to its class: {"wave_000.txt": "wave", "walk.bvh": "walk", …}.
// Any format converters/motion_io reads; HMC motions (text, layout hmc) go through f1 first.
#include <filesystem>
#include <string>
#include <vector>

#include "mmmsim/converters/motion_io.hpp"
#include "mmmsim/recognition/model.hpp"

namespace mmmsim::recognition {

/// Reads a motion and brings it to the MMM: layout "mmm" as is, "hmc" through f1 (the tracker's
/// output). Throws InputError for an unreadable file or another layout (naming the file).
Motion readMotionForRecognition(const std::filesystem::path& path, const converters::FormatOptions& options = {});

/// The labelled motions of `dir` in the order of the labels file's keys (sorted). The labels file is
/// `dir`/labels.json unless `labels` is given (a read-only directory of others' captures gets its
/// labels from elsewhere); its paths are relative to `dir`. Throws InputError for a missing or
/// malformed labels file, a label that is not a non-empty string, or a bad motion file.
std::vector<LabelledMotion> readLabelledDirectory(const std::filesystem::path& dir, const converters::FormatOptions& options = {},
                                                  const std::filesystem::path& labels = {});

}  // namespace mmmsim::recognition
