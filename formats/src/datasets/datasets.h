// Importers for the public Kinect skeleton datasets puppet trains and tests on: MSR Action3D,
// UTKinect-Action3D, MSRC-12, Microsoft's Kinect v2 LabanotationSuite captures and NTU RGB+D.
// Each one turns a dataset file into a Recording in puppet's units (millimetres, seconds,
// Kinect camera space kept as is) and keeps the dataset's labels as metadata and segments.
// docs/formats/datasets.md says, per dataset, what is read and how the labels map.
//
// Metadata keys every importer sets: "source" (the file's name), "dataset" (dataset_name()),
// "fps_nominal", "units_original". When the dataset gives them (the file name or a label
// file): "class", "action_id", "subject", "repetition". Dataset-specific extras are
// documented in docs/formats/datasets.md.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/error.h"
#include "model/recording.h"

namespace puppet::formats {

enum class Dataset { MsrAction3D, UTKinect, Msrc12, KinectV2Labanotation, NtuRgbd };

// Recognises a dataset file by its name pattern and by the shape of its first record
// (column count, delimiter). The shape decides when it is unambiguous, so a renamed file is
// still recognised; the name decides when the content is too damaged to have a shape (the
// importer then reports the damage with its line). nullopt when neither says anything.
std::optional<Dataset> detect_dataset(const std::string& path, std::string_view content);

struct DatasetOptions {
  std::optional<Dataset> force;  // skip detection
  // NTU RGB+D: which body to import, counted in the order bodies first appear in the file
  // (0 = the first tracked body). Frames without that body have every joint NotTracked.
  int ntu_body = 0;
};

// Reads `path` and imports it. Throws FormatError("not a known Kinect dataset file ...")
// when the dataset can't be detected, and FormatError with the file and line on bad input.
// The result always passes Recording::validate().
Recording import_dataset(const std::string& path, const DatasetOptions& options = {});

// The same on content already in memory; `path` names the file in errors and labels (and,
// for UTKinect, where actionLabel.txt is looked for).
Recording import_dataset_content(const std::string& path, std::string_view content,
                                 const DatasetOptions& options = {});

// "MSR Action3D", "UTKinect-Action3D", "MSRC-12", "Kinect v2 LabanotationSuite", "NTU RGB+D".
const char* dataset_name(Dataset dataset);

}  // namespace puppet::formats
