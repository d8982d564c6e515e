#pragma once
/// StageParams of one stage: its ParamTable and its member of PipelineOptions. Included by the
/// stages' definitions only (it brings nlohmann/json.hpp).

#include <memory>
#include <nlohmann/json.hpp>

#include "core/params_json.hpp"
#include "process/pipeline.hpp"

namespace helix::process {

template <class Options>
class TableAt final : public StageParams {
 public:
  TableAt(const ParamTable<Options>& table, Options PipelineOptions::*member)
      : table_(table), member_(member) {}

  const std::string& owner() const override { return table_.owner(); }
  std::vector<BoundParam> bind(PipelineOptions& o) const override {
    return table_.bind(o.*member_);
  }
  void validate(const PipelineOptions& o) const override { table_.validate(o.*member_); }
  void apply_json(PipelineOptions& o, const nlohmann::json& keys,
                  const std::string& where) const override {
    table_.apply_json(o.*member_, keys, where);
  }
  nlohmann::json to_json(const PipelineOptions& o) const override {
    return table_.to_json(o.*member_);
  }
  nlohmann::json describe() const override { return table_.describe(); }

 private:
  const ParamTable<Options>& table_;
  Options PipelineOptions::*member_;
};

/// The options of a stage: `Options::params()` at `member` of PipelineOptions.
template <class Options>
std::unique_ptr<const StageParams> options_at(Options PipelineOptions::*member) {
  return std::make_unique<TableAt<Options>>(Options::params(), member);
}

}  // namespace helix::process
