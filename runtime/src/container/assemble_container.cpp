#include "container/assemble_container.h"

#include <string.h>

#include "container/crc32.h"

namespace puppet::rt::container {
namespace {

uint64_t aligned_up(uint64_t n) {
  return (n + kSectionAlignment - 1) & ~uint64_t{kSectionAlignment - 1};
}

uint64_t table_end(uint32_t section_count) {
  return aligned_up(sizeof(FileHeader) + uint64_t{sizeof(SectionEntry)} * section_count);
}

}  // namespace

uint32_t assembled_size(const ContainerFormat& format, const SectionInput* sections,
                        uint32_t section_count) {
  if (section_count > format.max_sections || (section_count > 0 && !sections)) return 0;
  uint64_t end = table_end(section_count);
  for (uint32_t i = 0; i < section_count; ++i) {
    if (sections[i].size > 0 && !sections[i].data) return 0;
    end = aligned_up(end + sections[i].size);
  }
  return end > format.max_bytes ? 0 : static_cast<uint32_t>(end);
}

uint32_t assemble(const ContainerFormat& format, const SectionInput* sections,
                  uint32_t section_count, void* out, size_t capacity) {
  const uint32_t total = assembled_size(format, sections, section_count);
  if (total == 0 || !out || capacity < total) return 0;
  uint8_t* bytes = static_cast<uint8_t*>(out);
  memset(bytes, 0, total);

  FileHeader header;
  memcpy(header.magic, format.magic, sizeof header.magic);
  header.version_major = format.major;
  header.version_minor = format.minor;
  header.total_size = total;
  header.payload_crc32 = 0;
  header.section_count = static_cast<uint16_t>(section_count);
  header.header_size = sizeof(FileHeader);
  header.flags = 0;
  header.reserved = 0;

  uint64_t offset = table_end(section_count);
  for (uint32_t i = 0; i < section_count; ++i) {
    const SectionInput& s = sections[i];
    const SectionEntry entry = {s.id, static_cast<uint32_t>(offset), s.size, s.count};
    memcpy(bytes + sizeof(FileHeader) + i * sizeof(SectionEntry), &entry, sizeof entry);
    if (s.size > 0) memcpy(bytes + offset, s.data, s.size);
    offset = aligned_up(offset + s.size);
  }
  header.payload_crc32 = crc32(bytes + sizeof(FileHeader), total - sizeof(FileHeader));
  memcpy(bytes, &header, sizeof header);
  return total;
}

}  // namespace puppet::rt::container
