#include "run_inputs.h"

#include <string_view>

#include "core/files.h"

namespace puppet::test {

std::string write_model_file(const std::string& dir, const ModelBytes& bytes,
                             const std::string& name) {
  const std::string path = dir + "/" + name;
  formats::write_file_atomic(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  return path;
}

formats::UserFrame recording_frame(const puppet_user_frame& user, double time_s,
                                   formats::TrackingState state) {
  formats::UserFrame frame;
  frame.time_s = time_s;
  for (const auto& p : user.position_mm) {
    frame.position_mm.push_back({double(p[0]), double(p[1]), double(p[2])});
    frame.state.push_back(state);
  }
  return frame;
}

}  // namespace puppet::test
