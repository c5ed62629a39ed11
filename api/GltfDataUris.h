#pragma once
// A glTF asset's data: URIs decoded by phongd, under the request's work budget
// (WorkBudget.h), instead of by tinygltf.
//
// tinygltf parses the asset's JSON and decodes every base64 data: URI of a
// buffer or an image inside one call, with no loop of ours in between: for a
// .gltf of tens of megabytes that is a second or more that no deadline can
// stop. Here the JSON is read through the budgeted iterator (BudgetedChars.h),
// each data: URI that tinygltf would decode is taken out of it and decoded by
// decodeBase64 (Base64.h), which looks at the budget as it goes, and its place
// in the JSON is given a file name; tinygltf then reads a JSON without them,
// and each buffer or image as a file of that name (GltfLoader.cpp's file
// callbacks). What tinygltf is left to do unchecked is in proportion to the
// asset's description, not to its buffers.
#include <functional>
#include <map>
#include <string>
#include <string_view>

namespace phongd {

struct DecodedDataUris {
    std::string description;                   // the JSON, each such uri replaced by its file's name
    std::map<std::string, std::string> files;  // name → the bytes its data: URI held
    std::string problem;                       // set: a data: URI phongd refuses, in words
};

// description: the asset's JSON, already read once (and found valid) by the
// loader's description pass. nameTaken: whether a name is one the asset's own
// uris use already; a decoded buffer never takes such a name.
// May throw WorkBudgetSpent.
DecodedDataUris decodeDataUris(std::string_view description, const std::function<bool(const std::string&)>& nameTaken);

// Whether tinygltf 2.7.0 would decode this uri itself (its IsDataURI: a
// "data:" URI of one of the media types it knows, in base64).
bool isTinygltfDataUri(std::string_view uri);

}  // namespace phongd
