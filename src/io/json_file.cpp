// A JSON file that must hold an object (arches/json_file.h).
#include "arches/json_file.h"

#include <fstream>
#include <stdexcept>

namespace arches {

nlohmann::json read_json_object(const std::string& path, const std::string& what) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot be read; expected " + what);
    nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (!j.is_object()) throw std::runtime_error(path + ": not a JSON object; expected " + what);
    return j;
}

}  // namespace arches
