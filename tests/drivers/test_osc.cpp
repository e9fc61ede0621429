// OSC encoding byte for byte, and the sink's bundles round-tripped over UDP on 127.0.0.1.
#include <catch2/catch.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "io/osc.h"
#include "io/osc_sink.h"
#include "osc_decode.h"

using namespace puppet::drivers;

namespace {

// A UDP socket bound to 127.0.0.1 at a port the kernel picks (returned in `port`).
int loopback_receiver(int& port) {
  const int receiver = ::socket(AF_INET, SOCK_DGRAM, 0);
  REQUIRE(receiver >= 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // 127.0.0.1 only
  addr.sin_port = 0;
  REQUIRE(::bind(receiver, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0);
  socklen_t len = sizeof addr;
  REQUIRE(::getsockname(receiver, reinterpret_cast<sockaddr*>(&addr), &len) == 0);
  port = ntohs(addr.sin_port);
  return receiver;
}

}  // namespace

TEST_CASE("an OSC message: padded address, type tags, big-endian arguments") {
  // The example of the OSC 1.0 spec: "/oscillator/4/frequency" ,f 440.0
  const auto bytes = io::osc::Message("/oscillator/4/frequency").add(440.0f).encode();
  const std::vector<std::uint8_t> expected = {
      '/', 'o', 's', 'c', 'i', 'l', 'l', 'a', 't', 'o', 'r', '/', '4',  '/',  'f', 'r',
      'e', 'q', 'u', 'e', 'n', 'c', 'y', 0,   ',', 'f', 0,   0,   0x43, 0xdc, 0,   0};
  CHECK(bytes == expected);
  // "/foo" ,iisff 1000 -1 "hello" 1.234 5.678, also from the spec.
  const auto foo = io::osc::Message("/foo")
                       .add(std::int32_t{1000})
                       .add(std::int32_t{-1})
                       .add(std::string_view("hello"))
                       .add(1.234f)
                       .add(5.678f)
                       .encode();
  const std::vector<std::uint8_t> foo_expected = {
      0x2f, 0x66, 0x6f, 0x6f, 0,    0,    0,    0,    0x2c, 0x69, 0x69, 0x73, 0x66, 0x66,
      0,    0,    0,    0,    0x03, 0xe8, 0xff, 0xff, 0xff, 0xff, 0x68, 0x65, 0x6c, 0x6c,
      0x6f, 0,    0,    0,    0x3f, 0x9d, 0xf3, 0xb6, 0x40, 0xb5, 0xb2, 0x2d};
  CHECK(foo == foo_expected);
  CHECK_THROWS(io::osc::Message("no-slash"));
}

TEST_CASE("a bundle: #bundle, time tag, size-prefixed elements") {
  io::osc::Bundle b(0x0102030405060708ull);
  b.add(io::osc::Message("/a").add(std::int32_t{7}));
  const auto bytes = b.encode();
  const std::vector<std::uint8_t> expected = {'#', 'b', 'u', 'n', 'd', 'l', 'e', 0, 1,  2,   3,
                                              4,   5,   6,   7,   8,   0,   0,   0, 12, '/', 'a',
                                              0,   0,   ',', 'i', 0,   0,   0,   0, 0,  7};
  CHECK(bytes == expected);
}

TEST_CASE("character frames stream over UDP on loopback and decode") {
  int port = 0;
  const int receiver = loopback_receiver(port);

  io::CharacterFrame frame;
  frame.number = 41;
  frame.time_s = 41 / 30.0;
  frame.joints = {{"hip", {1, 0, 0, 0}}, {"tail_1", {0.5, 0.5, -0.5, 0.5}}};
  frame.root_translation_mm = {10.5, -20, 3000};
  frame.class_index = 1;
  frame.class_name = "wave";
  frame.blend_weight = 0.25f;
  frame.fading_class_index = 0;
  frame.fading_class_name = "idle";
  frame.user_weight = 0.75f;
  io::OscSink sink("127.0.0.1:" + std::to_string(port));
  for (int i = 0; i < 3; ++i) sink.add(frame);
  CHECK(sink.sent() == 3);

  for (int i = 0; i < 3; ++i) {
    pollfd p{receiver, POLLIN, 0};
    REQUIRE(::poll(&p, 1, 2000) == 1);
    std::vector<std::uint8_t> buffer(65536);
    const ssize_t n = ::recv(receiver, buffer.data(), buffer.size(), 0);
    REQUIRE(n > 0);
    buffer.resize(static_cast<std::size_t>(n));
    CHECK(buffer == io::encode_character_frame(frame));
    const auto bundle = test::decode_osc_bundle(buffer);
    CHECK(bundle.time_tag == io::osc::kImmediately);
    REQUIRE(bundle.messages.size() == 9);
    CHECK(bundle.messages[0].address == "/puppet/frame");
    REQUIRE(bundle.messages[0].args.size() == 2);
    CHECK(std::get<std::int32_t>(bundle.messages[0].args[0]) == 41);
    CHECK(std::get<float>(bundle.messages[0].args[1]) == static_cast<float>(41 / 30.0));
    CHECK(bundle.messages[1].address == "/puppet/joint/hip");
    CHECK(bundle.messages[2].address == "/puppet/joint/tail_1");
    REQUIRE(bundle.messages[2].args.size() == 4);
    CHECK(std::get<float>(bundle.messages[2].args[0]) == 0.5f);
    CHECK(std::get<float>(bundle.messages[2].args[2]) == -0.5f);
    CHECK(bundle.messages[3].address == "/puppet/root");
    CHECK(std::get<float>(bundle.messages[3].args[0]) == 10.5f);
    CHECK(std::get<float>(bundle.messages[3].args[2]) == 3000.0f);
    CHECK(bundle.messages[4].address == "/puppet/class");
    REQUIRE(bundle.messages[4].args.size() == 2);
    CHECK(std::get<std::string>(bundle.messages[4].args[0]) == "wave");
    CHECK(std::get<std::int32_t>(bundle.messages[4].args[1]) == 1);
    CHECK(bundle.messages[5].address == "/puppet/class_index");
    REQUIRE(bundle.messages[5].args.size() == 1);
    CHECK(std::get<std::int32_t>(bundle.messages[5].args[0]) == 1);
    CHECK(bundle.messages[6].address == "/puppet/blend");
    REQUIRE(bundle.messages[6].args.size() == 3);
    CHECK(std::get<float>(bundle.messages[6].args[0]) == 0.25f);
    CHECK(std::get<std::string>(bundle.messages[6].args[1]) == "idle");
    CHECK(std::get<std::int32_t>(bundle.messages[6].args[2]) == 0);
    CHECK(bundle.messages[7].address == "/puppet/blend_index");
    REQUIRE(bundle.messages[7].args.size() == 2);
    CHECK(std::get<float>(bundle.messages[7].args[0]) == 0.25f);
    CHECK(std::get<std::int32_t>(bundle.messages[7].args[1]) == 0);
    CHECK(bundle.messages[8].address == "/puppet/drive");
    CHECK(std::get<float>(bundle.messages[8].args[0]) == 0.75f);
  }
  ::close(receiver);
}

TEST_CASE("HOST:PORT parsing") {
  std::string host, port;
  io::split_host_port("127.0.0.1:9000", host, port);
  CHECK(host == "127.0.0.1");
  CHECK(port == "9000");
  io::split_host_port("[::1]:7000", host, port);
  CHECK(host == "::1");
  CHECK_THROWS(io::split_host_port("localhost", host, port));
  CHECK_THROWS(io::split_host_port("h:12x", host, port));
  CHECK_THROWS(io::split_host_port("h:0", host, port));
  CHECK_THROWS(io::split_host_port("h:65536", host, port));
  CHECK_THROWS(io::split_host_port("h:0000009000", host, port));
  io::split_host_port("h:65535", host, port);
  CHECK(port == "65535");
  CHECK_THROWS_WITH(io::OscSink("no-such-host.invalid:9000"),
                    Catch::StartsWith("cannot resolve OSC target no-such-host.invalid:9000"));
}

TEST_CASE("the skeleton description: its bytes, before the first frame and once a second") {
  puppet::formats::Skeleton rig;
  rig.name = "critter";
  rig.joints = {{"hip", -1, {0, 400, 0}, {1, 0, 0, 0}, false},
                {"tail_1", 0, {0, 50, -200}, {0.5, 0.5, -0.5, 0.5}, false}};
  const auto described = test::decode_osc_bundle(io::encode_skeleton(rig));
  REQUIRE(described.messages.size() == 1);
  const auto& m = described.messages[0];
  CHECK(m.address == "/puppet/skeleton");
  REQUIRE(m.args.size() == 2 + 2 * 9);
  CHECK(std::get<std::int32_t>(m.args[0]) == 2);
  CHECK(std::get<std::string>(m.args[1]) == "critter");
  CHECK(std::get<std::string>(m.args[2]) == "hip");
  CHECK(std::get<std::int32_t>(m.args[3]) == -1);
  CHECK(std::get<float>(m.args[5]) == 400.0f);
  CHECK(std::get<std::string>(m.args[11]) == "tail_1");
  CHECK(std::get<std::int32_t>(m.args[12]) == 0);
  CHECK(std::get<float>(m.args[15]) == -200.0f);
  CHECK(std::get<float>(m.args[16]) == 0.5f);   // w
  CHECK(std::get<float>(m.args[18]) == -0.5f);  // y

  int port = 0;
  const int receiver = loopback_receiver(port);
  io::OscSink sink("127.0.0.1:" + std::to_string(port));
  sink.describe(rig);
  io::CharacterFrame frame;
  frame.joints = {{"hip", {1, 0, 0, 0}}, {"tail_1", {1, 0, 0, 0}}};
  // Frame times 0, 0.4, ..., 2.8 s: the skeleton before 0, 1.2 and 2.4 (each a second or more
  // after the last one sent), and once more when the time starts again from 0.
  std::string order;
  for (int i = 0; i < 9; ++i) {
    frame.number = static_cast<std::uint32_t>(i);
    frame.time_s = i < 8 ? 0.4 * i : 0;
    sink.add(frame);
  }
  for (;;) {
    pollfd p{receiver, POLLIN, 0};
    if (::poll(&p, 1, 200) != 1) break;
    std::vector<std::uint8_t> buffer(65536);
    const ssize_t n = ::recv(receiver, buffer.data(), buffer.size(), 0);
    REQUIRE(n > 0);
    buffer.resize(static_cast<std::size_t>(n));
    const auto bundle = test::decode_osc_bundle(buffer);
    order += bundle.messages.at(0).address == "/puppet/skeleton" ? 'S' : 'f';
  }
  ::close(receiver);
  CHECK(order ==
        "Sfff"
        "Sfff"
        "Sff"
        "Sf");
  CHECK(sink.sent() == 13);
  CHECK(sink.skeletons() == 4);

  rig.joints[1].name = "tail 1";
  CHECK_THROWS_WITH(sink.describe(rig), Catch::Contains("joint 1 'tail 1'") &&
                                            Catch::Contains("has a space at byte 4"));
}
