// The container every puppet file shares: the model (PUPPETMD, models/FORMAT.md) and the
// tracker (PUPPETTK, models/TRACKER-FORMAT.md). A 32-byte header (magic, version, size,
// CRC-32 of the payload), a table of sections, and the sections on 8-byte boundaries with
// zero padding. What tells the formats apart (magic, versions, limits, which sections there
// are) is a ContainerFormat; one piece of code opens and writes both.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace puppet::rt::container {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "the container is little-endian and read in place");

// The bytes must start on this boundary (every record's alignment divides it).
constexpr size_t kAlignment = 8;
constexpr uint32_t kSectionAlignment = 8;

struct FileHeader {
  uint8_t magic[8];
  uint16_t version_major;
  uint16_t version_minor;
  uint32_t total_size;     // bytes of the whole file, header included
  uint32_t payload_crc32;  // CRC-32 (IEEE 802.3) of bytes [sizeof(FileHeader), total_size)
  uint16_t section_count;
  uint16_t header_size;  // sizeof(FileHeader)
  uint32_t flags;        // none defined: 0
  uint32_t reserved;     // 0
};
static_assert(sizeof(FileHeader) == 32, "header layout");

struct SectionEntry {
  uint32_t id;      // the format's section id
  uint32_t offset;  // from the start of the file; a multiple of kSectionAlignment
  uint32_t size;    // bytes of the section's content (padding after it not counted)
  uint32_t count;   // records in the section (each section's meaning: the format's spec)
};
static_assert(sizeof(SectionEntry) == 16, "section entry layout");

// One section's bytes as the table gives them (data is nullptr when the section is absent).
struct SectionBytes {
  const uint8_t* data = nullptr;
  uint32_t size = 0;
  uint32_t count = 0;
};

// A section id a format defines: its name (for messages), the size of its records and how
// many it may hold. The table check refuses unknown ids and holds every fixed-record section
// to size == count * record size.
struct SectionSpec {
  uint32_t id;
  const char* name;
  uint32_t record_size;  // 0: records of their own shape (checked by the section's check)
  uint32_t max_count;
};

struct ContainerFormat {
  const uint8_t* magic;    // 8 bytes
  const char* magic_text;  // the same as text: "PUPPETMD"
  const char* noun;        // "model": "not a puppet model", "the model is format 2.0"
  uint16_t major, minor;   // the newest version this runtime reads (major equal, minor <=)
  uint32_t max_bytes;      // the largest total size, a multiple of 1 MiB (<= 2^31)
  uint16_t max_sections;
  const SectionSpec* specs;
  uint32_t spec_count;
};

}  // namespace puppet::rt::container
