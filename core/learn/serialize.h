// Binary (de)serialisation of matrices for the stage cache: magic "HRBM", type tag ('f' float,
// 'd' double), int64 rows, int64 cols, then the values row-major, little-endian host order.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/learn/types.h"

namespace hribench::learn {

std::string SerializeMatrix(const FeatureMatrix& m);
std::string SerializeMatrix(const Matrix& m);
// Throw hribench::Error on a malformed or truncated buffer.
FeatureMatrix DeserializeFeatureMatrix(const std::string& bytes);
// The same on `size` bytes at `data` (a part of a larger buffer, without copying it first).
FeatureMatrix DeserializeFeatureMatrix(const char* data, size_t size);
Matrix DeserializeMatrix(const std::string& bytes);

// Several blobs in one: magic "HRBP", uint64 count, `count` uint64 sizes, then the blobs.
std::string PackParts(const std::vector<std::string>& parts);
// Throws hribench::Error naming `what` on a malformed buffer or when the count differs from
// `expected` (0: any count).
std::vector<std::string> UnpackParts(const std::string& bytes, const char* what,
                                     size_t expected = 0);

}  // namespace hribench::learn
