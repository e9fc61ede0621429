// The clips: a table of (offset, size, name) and the clips back to back in the data section,
// each a ClipHeaderRecord for all the character's joints, its keys and root translations.
#include "jobs/clip_sample_job.h"
#include "model/opening.h"

namespace puppet::rt::model {

bool check_clips(Opening& o) {
  const SectionBytes table = o.section(kSectionClipTable);
  const SectionBytes data = o.section(kSectionClipData);
  if (!table.data && !data.data) return true;  // a model without clips
  const uint32_t n = table.data ? table.count : 0;
  if (!table.data || !data.data || data.count != n) {
    o.problem->refuse(PUPPET_ERROR_SECTION_CONTENT)
        .add(
            "the clip table and the clip data must "
            "both be there, with the same count");
    return false;
  }
  const ClipEntry* entries = reinterpret_cast<const ClipEntry*>(table.data);
  const uint32_t joints = o.view.settings->character_joints;
  uint64_t next = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const ClipEntry& e = entries[i];
    if (e.offset != next || e.name >= o.view.strings.count || e.reserved != 0) {
      o.refuse_in(kSectionClipTable)
          .add("clip ")
          .add(i)
          .add(": offset ")
          .add(e.offset)
          .add(" (expected ")
          .add(static_cast<uint32_t>(next))
          .add("), name string ")
          .add(uint32_t{e.name})
          .add(" or reserved field wrong");
      return false;
    }
    if (next + sizeof(ClipHeaderRecord) > data.size) {
      o.refuse_in(kSectionClipData).add("clip ").add(i).add(": no room for its header");
      return false;
    }
    const ClipHeaderRecord* header = reinterpret_cast<const ClipHeaderRecord*>(data.data + next);
    const uint64_t bytes = clip_bytes(header->frame_count, header->joint_count);
    if (header->joint_count != joints || e.size != bytes || next + bytes > data.size) {
      o.refuse_in(kSectionClipData)
          .add("clip ")
          .add(i)
          .add(": ")
          .add(uint32_t{header->frame_count})
          .add(" keys of ")
          .add(uint32_t{header->joint_count})
          .add(" joints (the character has ")
          .add(joints)
          .add(") do not make its ")
          .add(e.size)
          .add(" bytes inside the section");
      return false;
    }
    o.view.clip_data = data.data;
    o.view.clips = entries;
    o.view.clip_count = i + 1;
    const ClipView clip = o.view.clip(i);
    // The job's Validate is the one definition of a well-formed clip. It reads no output,
    // only its size: one scratch element stands for the character's joints.
    QuatQ30 scratch;
    ClipSampleJob job;
    job.clip = clip.header;
    job.keys = clip.keys;
    job.translations = clip.translations;
    job.rotations = {&scratch, joints};
    if (!job.Validate()) {
      o.refuse_in(kSectionClipData)
          .add("clip ")
          .add(i)
          .add(": its header's rate, flags or reserved bytes are wrong");
      return false;
    }
    next += bytes;
  }
  if (next != data.size) {
    o.refuse_in(kSectionClipData)
        .add(static_cast<uint32_t>(data.size - next))
        .add(" bytes after the last clip");
    return false;
  }
  o.view.clip_data = data.data;
  o.view.clips = entries;
  o.view.clip_count = n;
  return true;
}

}  // namespace puppet::rt::model
