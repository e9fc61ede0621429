#include "model/model_view.h"

namespace puppet::rt::model {

const char* ModelView::string(uint32_t index) const {
  if (index >= strings.count) return "";
  const uint32_t* offsets = reinterpret_cast<const uint32_t*>(strings.data);
  return reinterpret_cast<const char*>(strings.data + offsets[index]);
}

ClipView ModelView::clip(uint32_t index) const {
  ClipView v;
  if (index >= clip_count) return v;
  const uint8_t* at = clip_data + clips[index].offset;
  v.header = reinterpret_cast<const ClipHeaderRecord*>(at);
  const size_t frames = v.header->frame_count;
  const size_t keys = frames * v.header->joint_count;
  at += sizeof(ClipHeaderRecord);
  v.keys = {reinterpret_cast<const ClipKeyRecord*>(at), keys};
  at += sizeof(ClipKeyRecord) * keys;
  v.translations = {reinterpret_cast<const Vec3Mm*>(at), frames};
  return v;
}

Span<const uint32_t> ModelView::owned_by(uint32_t index) const {
  if (!owned || index >= class_count) return {};
  return {owned + size_t{index} * owned_words, owned_words};
}

}  // namespace puppet::rt::model
