#include "tracker/export/tracker_file.h"

#include <stdexcept>

#include "container/assemble_container.h"
#include "core/files.h"
#include "puppet/tracker.h"
#include "tracker/tracker_sections.h"

namespace puppet::trainer::tracker {
namespace {

template <typename T>
rt::container::SectionInput records(std::uint32_t id, const std::vector<T>& v) {
  return {id, v.data(), static_cast<std::uint32_t>(v.size() * sizeof(T)),
          static_cast<std::uint32_t>(v.size())};
}

}  // namespace

ModelBytes tracker_file_bytes(const TrackerContents& c) {
  const rt::container::SectionInput sections[] = {
      {rtk::kSectionSettings, &c.settings, sizeof c.settings, 1},
      records(rtk::kSectionJoints, c.joints),
      records(rtk::kSectionTrees, c.trees),
      records(rtk::kSectionNodes, c.nodes),
      records(rtk::kSectionLeaves, c.leaves),
      records(rtk::kSectionVotes, c.votes),
      records(rtk::kSectionDepthTable, c.depth_table)};
  const auto n = static_cast<std::uint32_t>(sizeof sections / sizeof sections[0]);
  const rt::container::ContainerFormat& format = rtk::tracker_container();
  const std::uint32_t total = rt::container::assembled_size(format, sections, n);
  if (total == 0) throw std::invalid_argument("the tracker would pass the format's 16 MiB");
  ModelBytes out(total);
  if (rt::container::assemble(format, sections, n, out.data(), out.size()) != total) {
    throw std::logic_error("the runtime's writer refused the tracker's sections");
  }
  return out;
}

void write_tracker_file(const std::string& path, const TrackerContents& contents) {
  const ModelBytes bytes = tracker_file_bytes(contents);
  puppet_tracker_info info;
  if (puppet_tracker_check(bytes.data(), bytes.size(), &info) != PUPPET_OK) {
    throw std::invalid_argument(path + ": the runtime refuses the tracker: " + info.message);
  }
  formats::write_file_atomic(path, bytes.view());
}

}  // namespace puppet::trainer::tracker
