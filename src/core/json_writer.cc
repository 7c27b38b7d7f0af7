#include "sixdof/core/json_writer.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

namespace sixdof {

/// The document and the containers open in it, innermost last. Only the innermost one grows,
/// so the pointers to the outer ones (elements of their parents) stay valid.
struct JsonWriter::Tree {
  nlohmann::ordered_json root;
  std::vector<nlohmann::ordered_json*> open;
  bool started = false;

  /// Places `value` as the next member or element; the placed value.
  nlohmann::ordered_json* Add(std::string_view key, nlohmann::ordered_json value) {
    if (open.empty()) {
      if (started) throw std::logic_error("JsonWriter: a second document value");
      started = true;
      root = std::move(value);
      return &root;
    }
    nlohmann::ordered_json& parent = *open.back();
    if (parent.is_array()) {
      parent.push_back(std::move(value));
      return &parent.back();
    }
    const auto [member, added] = parent.emplace(std::string(key), std::move(value));
    if (!added) throw std::logic_error("JsonWriter: member '" + std::string(key) + "' written twice");
    return &member.value();
  }

  void Close(bool array) {
    if (open.empty() || open.back()->is_array() != array)
      throw std::logic_error("JsonWriter: End does not match the open container");
    open.pop_back();
  }
};

JsonWriter::JsonWriter() : tree_(std::make_unique<Tree>()) {}
JsonWriter::~JsonWriter() = default;
JsonWriter::JsonWriter(JsonWriter&&) noexcept = default;
JsonWriter& JsonWriter::operator=(JsonWriter&&) noexcept = default;

JsonWriter& JsonWriter::BeginObject(std::string_view key) {
  tree_->open.push_back(tree_->Add(key, nlohmann::ordered_json::object()));
  return *this;
}

JsonWriter& JsonWriter::EndObject() {
  tree_->Close(false);
  return *this;
}

JsonWriter& JsonWriter::BeginArray(std::string_view key) {
  tree_->open.push_back(tree_->Add(key, nlohmann::ordered_json::array()));
  return *this;
}

JsonWriter& JsonWriter::EndArray() {
  tree_->Close(true);
  return *this;
}

JsonWriter& JsonWriter::Number(std::string_view key, double value) {
  if (std::isfinite(value)) {
    tree_->Add(key, value);
  } else {
    tree_->Add(key, nullptr);
  }
  return *this;
}

JsonWriter& JsonWriter::Integer(std::string_view key, long long value) {
  tree_->Add(key, value);
  return *this;
}

JsonWriter& JsonWriter::String(std::string_view key, std::string_view value) {
  tree_->Add(key, std::string(value));
  return *this;
}

JsonWriter& JsonWriter::Bool(std::string_view key, bool value) {
  tree_->Add(key, value);
  return *this;
}

JsonWriter& JsonWriter::Null(std::string_view key) {
  tree_->Add(key, nullptr);
  return *this;
}

std::string JsonWriter::str() const {
  return tree_->root.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace sixdof
