#pragma once
// The numbers of an OBJ document and of its MTL, checked as text before
// tinyobjloader reads them. tinyobjloader takes what it can't read as a number
// for 0 ("v nan 0 0", "Kd inf 0 0") and reads indices with atoi, which
// overflows; the inline path refuses both, so these say where instead.
#include <optional>
#include <string>
#include <string_view>

namespace phongd {

// nullopt: every value of a "v", "vn" or "vt" line is a finite decimal number
// (finite as a 32-bit float too), every value of a "vw" line one within a
// 32-bit int, and every index of an "f" line a nonzero integer within a 32-bit
// int. Otherwise the first problem, naming its line.
std::optional<std::string> checkObjNumbers(std::string_view obj);

// The same for the MTL's numeric statements (Ka, Kd, Ks, Ke, Tf, Ns, Ni, d,
// Tr, illum).
std::optional<std::string> checkMtlNumbers(std::string_view mtl);

}  // namespace phongd
