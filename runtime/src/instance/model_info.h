// The summary puppet_model_check and puppet_instance_info give.
#pragma once

#include "model/model_view.h"
#include "model/open_model.h"
#include "puppet/puppet.h"

namespace puppet::rt {

// From a valid model.
void fill_model_info(const model::ModelView& model, puppet_model_info* info);
// From a refused one: what the header could say, and the problem's message.
void fill_refused_info(const void* bytes, size_t size, const model::Problem& problem,
                       puppet_model_info* info);

}  // namespace puppet::rt
