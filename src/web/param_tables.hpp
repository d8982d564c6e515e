#pragma once
/// GET /api/params: every parameter table the API accepts, described for the page's forms.

#include <nlohmann/json.hpp>

namespace helix::web {

/// {"acquisition": [...], "sim": [...], "preprocess": [...], ...} (ParamTable::describe).
nlohmann::json param_tables();

}  // namespace helix::web
