#pragma once
// The panel's widgets for a table of scene parameters (wisp/params.h): one
// per row, labelled with its key and unit. A drag moves over the row's slider
// range (soft), and whatever is dragged or typed is clamped to the range the
// scene loader accepts, so an edited scene always loads.

#include <functional>

#include "wisp/params.h"

namespace wisp::viewer {

// Asked before each row; returns true when it drew the row itself (setting
// `changed` when the value changed).
using RowHook = std::function<bool(const params::Param&, bool& changed)>;

bool edit_param(const params::Param& p, void* owner);
bool edit_params(const params::Table& t, void* owner, const RowHook& hook = {});

}  // namespace wisp::viewer
