#pragma once
// The C3D part of the converters: reader, writer, data model, subject prefixes.
#include "mmmsim/converters/c3d/capture.hpp"
#include "mmmsim/converters/c3d/encoding.hpp"
#include "mmmsim/converters/c3d/parameters.hpp"
#include "mmmsim/converters/c3d/reader.hpp"
#include "mmmsim/converters/c3d/subjects.hpp"
#include "mmmsim/converters/c3d/writer.hpp"
