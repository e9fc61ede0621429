// The live path's first readers: isochronous packets (kinect/iso_packet.h) into the frame
// assembler (kinect/frame_assembler.h), and every delivered frame through the 11-bit
// unpacking (kinect/depth_bits.h). stream_input.h says how an input becomes packets: headers
// with any magic, flag, sequence number and timestamp, packets of any length, stream ends.
//
// Beyond the sanitizers it checks what the assembler promises: a frame is delivered whole,
// of the layout's size, stamped with its end packet's timestamp, and (synthesized data) made
// of packets in order; the counts add up. Each vector kernel must unpack what the portable
// one does, and packing the values again must give the bytes back.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "kinect/depth_bits.h"
#include "kinect/frame_assembler.h"
#include "kinect/iso_packet.h"
#include "stream_input.h"

namespace {

namespace kinect = puppet::drivers::kinect;

void require(bool ok) {
  if (!ok) std::abort();
}

// The first `n` bytes as packed depth, in a buffer of exactly the bytes the pixels take (a
// kernel reading one byte further is a sanitizer report).
void check_unpacking(const std::uint8_t* bytes, std::size_t n) {
  const std::size_t pixels = n * 8 / 11;
  const std::size_t packed_bytes = kinect::packed_11bit_bytes(pixels);
  require(packed_bytes <= n);
  const std::vector<std::uint8_t> packed(bytes, bytes + packed_bytes);
  std::vector<std::uint16_t> portable(pixels);
  kinect::unpack_depth_11bit_with(kinect::UnpackKernel::Portable, packed.data(), pixels,
                                  portable.data());
  for (kinect::UnpackKernel kernel : kinect::unpack_kernels_available()) {
    std::vector<std::uint16_t> values(pixels);
    kinect::unpack_depth_11bit_with(kernel, packed.data(), pixels, values.data());
    require(values == portable);
  }
  for (std::uint16_t v : portable) require(v < 2048);
  std::vector<std::uint8_t> again(packed_bytes);
  kinect::pack_depth_11bit(portable.data(), pixels, again.data());
  // Bits of a last partial byte past the last value are not any value's: the packer zeroes them.
  const unsigned tail_bits = static_cast<unsigned>(pixels * 11 % 8);
  const std::uint8_t last_mask =
      tail_bits == 0 ? 0xFF : static_cast<std::uint8_t>(0xFF00u >> tail_bits);
  for (std::size_t i = 0; i < packed_bytes; ++i) {
    const std::uint8_t mask = i + 1 == packed_bytes ? last_mask : 0xFF;
    require((again[i] & mask) == (packed[i] & mask));
  }
}

// Most of a camera frame is 422 400 bytes; its unpacking is checked on a prefix (the same
// code, fewer groups) so that a fuzzer can afford it on every frame.
constexpr std::size_t kUnpackChecked = 4096 + 7;

struct Run {
  kinect::StreamLayout layout;
  bool synthesized = false;
  std::uint32_t end_timestamp = 0;  // of the packet being fed
  std::uint64_t frames = 0;

  void on_frame(const kinect::AssembledFrame& frame) {
    ++frames;
    require(frame.size == layout.frame_bytes);
    require(frame.timestamp == end_timestamp);
    if (synthesized) {
      const std::size_t packets = layout.packets_per_frame();
      for (std::size_t i = 0; i < packets; ++i) {
        const std::uint8_t expected = static_cast<std::uint8_t>(frame.bytes[0] + i);
        const std::size_t begin = i * layout.packet_data;
        const std::size_t end = std::min(begin + layout.packet_data, frame.size);
        for (std::size_t k = begin; k < end; ++k) require(frame.bytes[k] == expected);
      }
    }
    check_unpacking(frame.bytes, std::min(frame.size, kUnpackChecked));
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  check_unpacking(data, std::min(size, kUnpackChecked));

  Run run;
  std::size_t at = 0;
  run.layout = puppet::fuzz::stream_layout(data, size, at);
  run.synthesized = (data[0] & puppet::fuzz::kStreamSynthesized) != 0;
  kinect::FrameAssembler assembler(run.layout,
                                   [&run](const kinect::AssembledFrame& f) { run.on_frame(f); });
  std::uint64_t fed = 0;
  std::vector<std::uint8_t> packet;
  while (at + 2 <= size) {
    const std::uint16_t word = static_cast<std::uint16_t>(data[at] | data[at + 1] << 8);
    at += 2;
    if (word == puppet::fuzz::kStreamFinish) {
      assembler.finish();
      continue;
    }
    const std::size_t length = word % (puppet::fuzz::kStreamMaxPacket + 1);
    if (run.synthesized) {
      const std::size_t header = std::min({length, kinect::kPacketHeaderBytes, size - at});
      packet.assign(data + at, data + at + header);
      at += header;
      if (length > header) packet.resize(length, header > 5 ? packet[5] : 0);
    } else {
      const std::size_t n = std::min(length, size - at);
      packet.assign(data + at, data + at + n);
      at += n;
    }
    kinect::PacketHeader h;
    if (kinect::parse_packet_header(packet.data(), packet.size(), h) == kinect::PacketCheck::Ok) {
      run.end_timestamp = h.timestamp;
    }
    assembler.feed(packet.data(), packet.size());
    ++fed;
  }
  assembler.finish();

  const kinect::AssemblerStats& s = assembler.stats();
  require(s.packets == fed);
  require(s.frames_delivered == run.frames);
  require(s.zero_length + s.bad_header + s.other_stream <= s.packets);
  return 0;
}
