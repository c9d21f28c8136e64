#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <string>

#include "canopen/sdo.hpp"

namespace rig::canopen {
namespace {

std::array<std::uint8_t, 8> bytes(std::initializer_list<int> b) {
  std::array<std::uint8_t, 8> out{};
  std::size_t i = 0;
  for (int v : b) out[i++] = static_cast<std::uint8_t>(v);
  return out;
}

TEST(SdoCodec, ExpeditedDownloadOfU32MatchesCia301BytePattern) {
  const std::array<std::uint8_t, 4> v{0x78, 0x56, 0x34, 0x12};
  const CanFrame f = sdo_download_expedited(5, {0x1017, 0x00}, v.data(), 4);
  EXPECT_EQ(f.id, 0x605u);
  EXPECT_EQ(f.len, 8);
  // 0x23 = ccs 1, n 0, e 1, s 1.
  EXPECT_EQ(f.data, bytes({0x23, 0x17, 0x10, 0x00, 0x78, 0x56, 0x34, 0x12}));
}

TEST(SdoCodec, ExpeditedDownloadSizeBitsCountUnusedBytes) {
  const std::array<std::uint8_t, 2> v{0xE8, 0x03};  // 1000 ms as UNSIGNED16
  const CanFrame f = sdo_download_expedited(1, {0x1017, 0}, v.data(), 2);
  // n = 2 unused -> 0x23 | (2 << 2) = 0x2B.
  EXPECT_EQ(f.data[0], 0x2B);
  const std::array<std::uint8_t, 1> b{0x09};
  EXPECT_EQ(sdo_download_expedited(1, {0x6060, 0}, b.data(), 1).data[0], 0x2F);
  const auto r = decode_sdo_request(f);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->type, SdoRequestType::download_initiate);
  EXPECT_TRUE(r->expedited);
  EXPECT_EQ(r->data_len, 2u);
  EXPECT_EQ(r->mux, (Multiplexer{0x1017, 0}));
  EXPECT_EQ(r->data[0], 0xE8);
  EXPECT_EQ(r->data[1], 0x03);
}

TEST(SdoCodec, UploadInitiateAndExpeditedResponseRoundTrip) {
  const CanFrame q = sdo_upload_initiate(3, {0x6061, 0});
  EXPECT_EQ(q.id, 0x603u);
  EXPECT_EQ(q.data, bytes({0x40, 0x61, 0x60, 0x00}));
  const std::array<std::uint8_t, 1> mode{0x09};
  const CanFrame a = sdo_upload_expedited_response(3, {0x6061, 0}, mode.data(), 1);
  EXPECT_EQ(a.id, 0x583u);
  EXPECT_EQ(a.data, bytes({0x4F, 0x61, 0x60, 0x00, 0x09}));
  const auto r = decode_sdo_response(a);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->type, SdoResponseType::upload_initiate);
  EXPECT_TRUE(r->expedited);
  EXPECT_EQ(r->data_len, 1u);
  EXPECT_EQ(r->data[0], 0x09);
}

TEST(SdoCodec, DownloadResponseIs0x60WithTheMultiplexer) {
  const CanFrame a = sdo_download_initiate_response(2, {0x1A00, 0x02});
  EXPECT_EQ(a.id, 0x582u);
  EXPECT_EQ(a.data, bytes({0x60, 0x00, 0x1A, 0x02}));
  const auto r = decode_sdo_response(a);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->type, SdoResponseType::download_initiate);
  EXPECT_EQ(r->mux, (Multiplexer{0x1A00, 2}));
}

TEST(SdoCodec, SegmentedDownloadCarriesSizeThenToggledSegments) {
  const CanFrame init = sdo_download_initiate(1, {0x1008, 0}, 10);
  // ccs 1, e 0, s 1 = 0x21; size 10 as UNSIGNED32.
  EXPECT_EQ(init.data, bytes({0x21, 0x08, 0x10, 0x00, 0x0A, 0, 0, 0}));
  const char* text = "rigd-drive";
  const auto* p = reinterpret_cast<const std::uint8_t*>(text);
  const CanFrame s0 = sdo_download_segment(1, false, p, 7, false);
  EXPECT_EQ(s0.data[0], 0x00);  // t 0, n 0, c 0
  EXPECT_EQ(std::memcmp(&s0.data[1], "rigd-dr", 7), 0);
  const CanFrame s1 = sdo_download_segment(1, true, p + 7, 3, true);
  // t 1 (0x10), n = 4 unused (4 << 1 = 0x08), c 1 -> 0x19.
  EXPECT_EQ(s1.data[0], 0x19);
  const auto r = decode_sdo_request(s1);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->type, SdoRequestType::download_segment);
  EXPECT_TRUE(r->toggle);
  EXPECT_TRUE(r->last);
  EXPECT_EQ(r->data_len, 3u);
  EXPECT_EQ(std::memcmp(r->data.data(), "ive", 3), 0);
  const auto ri = decode_sdo_request(init);
  ASSERT_TRUE(ri);
  EXPECT_FALSE(ri->expedited);
  EXPECT_TRUE(ri->size_indicated);
  EXPECT_EQ(ri->size, 10u);
}

TEST(SdoCodec, SegmentedUploadResponsesAndRequestsToggle) {
  EXPECT_EQ(sdo_upload_segment_request(1, false).data[0], 0x60);
  EXPECT_EQ(sdo_upload_segment_request(1, true).data[0], 0x70);
  EXPECT_EQ(sdo_download_segment_response(1, true).data[0], 0x30);
  EXPECT_EQ(sdo_download_segment_response(1, false).data[0], 0x20);
  const CanFrame init = sdo_upload_initiate_response(1, {0x1008, 0}, 20);
  EXPECT_EQ(init.data, bytes({0x41, 0x08, 0x10, 0x00, 20, 0, 0, 0}));
  const std::array<std::uint8_t, 7> d{1, 2, 3, 4, 5, 6, 7};
  const CanFrame seg = sdo_upload_segment_response(1, true, d.data(), 6, true);
  EXPECT_EQ(seg.data[0], 0x13);  // t 1, n 1 (0x02), c 1
  const auto r = decode_sdo_response(seg);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->type, SdoResponseType::upload_segment);
  EXPECT_EQ(r->data_len, 6u);
  EXPECT_TRUE(r->toggle);
  EXPECT_TRUE(r->last);
  const auto q = decode_sdo_request(sdo_upload_segment_request(1, true));
  ASSERT_TRUE(q);
  EXPECT_EQ(q->type, SdoRequestType::upload_segment);
  EXPECT_TRUE(q->toggle);
}

TEST(SdoCodec, AbortCarriesCodeLittleEndianAndDecodesToText) {
  const CanFrame a = sdo_server_abort(4, {0x6060, 0}, sdo_abort::kNoObject);
  EXPECT_EQ(a.id, 0x584u);
  EXPECT_EQ(a.data, bytes({0x80, 0x60, 0x60, 0x00, 0x00, 0x00, 0x02, 0x06}));
  const auto r = decode_sdo_response(a);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->type, SdoResponseType::abort);
  EXPECT_EQ(r->abort_code, 0x06020000u);
  EXPECT_EQ(std::string(sdo_abort_text(r->abort_code)),
            "object does not exist in the object dictionary");
  const auto c = decode_sdo_request(sdo_client_abort(4, {0x1017, 0}, sdo_abort::kTimeout));
  ASSERT_TRUE(c);
  EXPECT_EQ(c->type, SdoRequestType::abort);
  EXPECT_EQ(c->abort_code, 0x05040000u);
}

TEST(SdoCodec, AbortTableNamesTheCommonCodes) {
  EXPECT_EQ(std::string(sdo_abort_text(0x05030000)), "toggle bit not alternated");
  EXPECT_EQ(std::string(sdo_abort_text(0x05040000)), "SDO protocol timed out");
  EXPECT_NE(std::string(sdo_abort_text(0x05040001)).find("command specifier"), std::string::npos);
  EXPECT_NE(std::string(sdo_abort_text(0x06010000)).find("unsupported access"), std::string::npos);
  EXPECT_NE(std::string(sdo_abort_text(0x06010001)).find("write-only"), std::string::npos);
  EXPECT_NE(std::string(sdo_abort_text(0x06010002)).find("read-only"), std::string::npos);
  EXPECT_NE(std::string(sdo_abort_text(0x06040041)).find("cannot be mapped"), std::string::npos);
  EXPECT_NE(std::string(sdo_abort_text(0x06040042)).find("PDO length"), std::string::npos);
  EXPECT_NE(std::string(sdo_abort_text(0x06070010)).find("length of service parameter does not"),
            std::string::npos);
  EXPECT_EQ(std::string(sdo_abort_text(0x06090011)), "sub-index does not exist");
  EXPECT_NE(std::string(sdo_abort_text(0x06090030)).find("value range"), std::string::npos);
  EXPECT_EQ(std::string(sdo_abort_text(0x08000000)), "general error");
  EXPECT_NE(std::string(sdo_abort_text(0x08000021)).find("local control"), std::string::npos);
  EXPECT_NE(std::string(sdo_abort_text(0x08000022)).find("device state"), std::string::npos);
  EXPECT_EQ(std::string(sdo_abort_text(0x12345678)), "unknown SDO abort code");
}

TEST(SdoCodec, DecodersRejectWrongDirectionLengthAndBlockTransfers) {
  const std::array<std::uint8_t, 4> v{1, 2, 3, 4};
  const CanFrame req = sdo_download_expedited(1, {0x1017, 0}, v.data(), 4);
  EXPECT_FALSE(decode_sdo_response(req));  // a request is not a response
  CanFrame short_frame = req;
  short_frame.len = 4;
  EXPECT_FALSE(decode_sdo_request(short_frame));
  CanFrame block = req;
  block.data[0] = 0xC0;  // ccs 6: block download
  EXPECT_FALSE(decode_sdo_request(block));
}

TEST(SdoCodec, ExpeditedWithoutSizeIndicationTakesAllFourBytes) {
  const std::array<std::uint8_t, 1> one{0};
  CanFrame f = sdo_upload_expedited_response(1, {0x6041, 0}, one.data(), 1);
  f.data[0] = 0x42;  // e 1, s 0
  f.data[4] = 0x37;
  const auto r = decode_sdo_response(f);
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->expedited);
  EXPECT_FALSE(r->size_indicated);
  EXPECT_EQ(r->data_len, 4u);
  EXPECT_EQ(r->data[0], 0x37);
}

}  // namespace
}  // namespace rig::canopen
