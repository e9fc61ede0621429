// The header and the checksum: everything before the section table can be trusted.
#include "container/crc32.h"
#include "container/open_container.h"

namespace puppet::rt::container {
namespace {

// Offsets of the fields the first checks read before the whole header is known to be there.
constexpr size_t kVersionEnd = 12;  // magic (8) + major (2) + minor (2)

uint16_t read_u16(const uint8_t* p) {
  return static_cast<uint16_t>(p[0] | (p[1] << 8));
}
uint32_t read_u32(const uint8_t* p) {
  return uint32_t{p[0]} | (uint32_t{p[1]} << 8) | (uint32_t{p[2]} << 16) | (uint32_t{p[3]} << 24);
}

// The bytes there are of the magic (a prefix of it passes: the size check follows).
bool is_magic(const ContainerFormat& format, const uint8_t* bytes, size_t size) {
  for (size_t i = 0; i < 8 && i < size; ++i) {
    if (bytes[i] != format.magic[i]) return false;
  }
  return true;
}

void refuse_short(Problem& p, size_t size) {
  p.refuse(PUPPET_ERROR_TRUNCATED)
      .add("only ")
      .add(static_cast<uint32_t>(size))
      .add(" bytes: the header needs 32");
}

}  // namespace

HeaderSummary read_header_summary(const ContainerFormat& format, const void* bytes, size_t size) {
  HeaderSummary s;
  const uint8_t* b = static_cast<const uint8_t*>(bytes);
  if (!b || size < kVersionEnd || !is_magic(format, b, size)) return s;
  s.major = read_u16(b + 8);
  s.minor = read_u16(b + 10);
  if (size >= sizeof(FileHeader)) {
    s.total_size = read_u32(b + 12);
    s.sections = read_u16(b + 20);
  }
  return s;
}

bool check_header(const ContainerFormat& format, const uint8_t* b, size_t buffer_size, Container* c,
                  Problem* problem) {
  Problem& p = *problem;
  if (!is_magic(format, b, buffer_size)) {
    p.refuse(PUPPET_ERROR_BAD_MAGIC)
        .add("not a puppet ")
        .add(format.noun)
        .add(" (the file does not start with ")
        .add(format.magic_text)
        .add(")");
    return false;
  }
  if (buffer_size < kVersionEnd) {
    refuse_short(p, buffer_size);
    return false;
  }
  const uint16_t major = read_u16(b + 8), minor = read_u16(b + 10);
  if (major != format.major || minor > format.minor) {
    p.refuse(PUPPET_ERROR_VERSION)
        .add("the ")
        .add(format.noun)
        .add(" is format ")
        .add(uint32_t{major})
        .add(".")
        .add(uint32_t{minor})
        .add("; this runtime reads format ")
        .add(uint32_t{format.major})
        .add(".0 to ")
        .add(uint32_t{format.major})
        .add(".")
        .add(uint32_t{format.minor});
    return false;
  }
  if (buffer_size < sizeof(FileHeader)) {
    refuse_short(p, buffer_size);
    return false;
  }
  const FileHeader* h = reinterpret_cast<const FileHeader*>(b);
  if (h->header_size != sizeof(FileHeader)) {
    p.refuse(PUPPET_ERROR_BAD_HEADER)
        .add("header size ")
        .add(uint32_t{h->header_size})
        .add(", format ")
        .add(uint32_t{format.major})
        .add(" has 32");
    return false;
  }
  if (h->flags != 0 || h->reserved != 0) {
    p.refuse(PUPPET_ERROR_BAD_HEADER).add("header flags or reserved field not 0");
    return false;
  }
  if (h->section_count > format.max_sections) {
    p.refuse(PUPPET_ERROR_BAD_HEADER)
        .add(uint32_t{h->section_count})
        .add(" sections, at most ")
        .add(uint32_t{format.max_sections})
        .add(" allowed");
    return false;
  }
  const uint32_t table_end =
      static_cast<uint32_t>(sizeof(FileHeader) + sizeof(SectionEntry) * h->section_count);
  if (h->total_size < table_end || h->total_size > format.max_bytes ||
      h->total_size % kSectionAlignment != 0) {
    p.refuse(PUPPET_ERROR_BAD_HEADER)
        .add("total size ")
        .add(h->total_size)
        .add(" is not a multiple of 8 between the end of the section table (")
        .add(table_end)
        .add(") and ")
        .add(format.max_bytes >> 20)
        .add(" MiB");
    return false;
  }
  if (h->total_size > buffer_size) {
    p.refuse(PUPPET_ERROR_TRUNCATED)
        .add("the header says ")
        .add(h->total_size)
        .add(" bytes, only ")
        .add(static_cast<uint32_t>(buffer_size))
        .add(" are there");
    return false;
  }
  c->bytes = b;
  c->total_size = h->total_size;
  c->header = h;
  c->table = reinterpret_cast<const SectionEntry*>(b + sizeof(FileHeader));
  return true;
}

bool check_checksum(const Container& c, Problem* problem) {
  const uint32_t payload = c.total_size - static_cast<uint32_t>(sizeof(FileHeader));
  const uint32_t crc = crc32(c.bytes + sizeof(FileHeader), payload);
  if (crc != c.header->payload_crc32) {
    problem->refuse(PUPPET_ERROR_CHECKSUM)
        .add("the payload's CRC-32 does not match the header's (the file is damaged)");
    return false;
  }
  return true;
}

}  // namespace puppet::rt::container
