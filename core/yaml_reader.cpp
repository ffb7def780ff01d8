#include "yaml_reader.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

namespace tp {
namespace {

SourceLoc locOf(const YAML::Mark& m, const std::string* file) {
    if (m.line < 0) return {file, 0, 0};
    return {file, m.line + 1, m.column + 1};
}

Value convert(const YAML::Node& n, const std::string* file, Diagnostics& diags) {
    SourceLoc loc = locOf(n.Mark(), file);
    switch (n.Type()) {
    case YAML::NodeType::Scalar: {
        Value v = Value::scalar(n.Scalar(), loc);
        v.quoted = n.Tag() == "!";
        return v;
    }
    case YAML::NodeType::Sequence: {
        Value v = Value::list(loc);
        for (const auto& item : n) v.push(convert(item, file, diags));
        return v;
    }
    case YAML::NodeType::Map: {
        Value v = Value::map(loc);
        std::unordered_map<std::string, SourceLoc> seen;
        for (const auto& kv : n) {
            SourceLoc keyLoc = locOf(kv.first.Mark(), file);
            if (!kv.first.IsScalar()) {
                diags.error(keyLoc, "a map key must be a plain text, not a list or a map");
                continue;
            }
            const std::string& key = kv.first.Scalar();
            auto [it, fresh] = seen.emplace(key, keyLoc);
            if (!fresh) {
                diags.error(keyLoc, "duplicate key `" + key + "` (first written at line " +
                                        std::to_string(it->second.line) + "); the second is ignored");
                continue;
            }
            v.entries().push_back({key, keyLoc, convert(kv.second, file, diags)});
        }
        return v;
    }
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
        break;
    }
    return Value::null(loc);
}

} // namespace

std::optional<Value> readYaml(const std::string& text, const std::string& fileName, Diagnostics& diags) {
    const std::string* file = internPath(fileName);
    try {
        YAML::Node root = YAML::Load(text);
        return convert(root, file, diags);
    } catch (const YAML::Exception& e) {
        diags.error(locOf(e.mark, file), "YAML syntax error: " + e.msg);
    }
    return std::nullopt;
}

std::optional<std::string> readTextFile(const std::string& path, Diagnostics& diags) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        diags.error({internPath(path), 0, 0}, "is a directory, not a file");
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        diags.error({internPath(path), 0, 0}, "cannot open the file");
        return std::nullopt;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

} // namespace tp
