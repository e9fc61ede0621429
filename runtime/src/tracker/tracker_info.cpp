#include "tracker/tracker_info.h"

#include <string.h>

#include "tracker/tracker_layout.h"
#include "tracker/tracker_sections.h"

namespace puppet::rt::tracker {
namespace {

void start(puppet_tracker_info* info, const Problem& problem) {
  memset(info, 0, sizeof *info);
  info->runtime_major = kFormatMajor;
  info->runtime_minor = kFormatMinor;
  memcpy(info->message, problem.text, sizeof info->message);
  info->message[sizeof info->message - 1] = '\0';
}

}  // namespace

void fill_tracker_info(const TrackerView& f, puppet_tracker_info* info) {
  Problem ok;
  ok.add("ok");
  start(info, ok);
  info->format_major = f.file.header->version_major;
  info->format_minor = f.file.header->version_minor;
  info->file_bytes = f.file.total_size;
  info->workspace_bytes = plan_tracker_workspace(f).total;
  info->trees = static_cast<uint16_t>(f.tree_count);
  info->parts = f.settings->part_count;
  info->max_tree_depth = static_cast<uint16_t>(f.tree_depth);
  info->sample_pixels = f.settings->sample_pixels;
  info->nodes = f.node_count;
  info->leaves = f.leaf_count;
  info->votes = f.vote_count;
}

void fill_refused_tracker_info(const void* bytes, size_t size, const Problem& problem,
                               puppet_tracker_info* info) {
  start(info, problem);
  const container::HeaderSummary h =
      container::read_header_summary(tracker_container(), bytes, size);
  info->format_major = h.major;
  info->format_minor = h.minor;
  info->file_bytes = h.total_size;
}

}  // namespace puppet::rt::tracker
