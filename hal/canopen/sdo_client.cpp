#include "hal/canopen/sdo_client.h"

#include <algorithm>

#include <fmt/format.h>

#include "hal/canopen/cob_id.h"
#include "hal/canopen/sdo_protocol.h"

namespace exo::hal::canopen {
namespace {

std::vector<std::uint8_t> littleEndian(std::uint32_t value, int bytes) {
    std::vector<std::uint8_t> out(static_cast<std::size_t>(bytes));
    for (int b = 0; b < bytes; ++b) out[b] = static_cast<std::uint8_t>(value >> (8 * b));
    return out;
}

}  // namespace

SdoClient::SdoClient(CanBus& bus, int node, double timeout_s)
    : bus_(bus), node_(node), timeout_s_(timeout_s) {}

void SdoClient::fail(std::uint16_t index, std::uint8_t subindex, const std::string& why,
                     std::uint32_t abort_code) const {
    throw SdoError(fmt::format("node {}: SDO 0x{:04X}:{:02X}: {}", node_, index, subindex, why),
                   abort_code);
}

CanFrame SdoClient::exchange(const CanFrame& request, std::uint16_t index, std::uint8_t subindex) {
    const CanStatus sent = bus_.send(request);
    if (sent != CanStatus::Ok) fail(index, subindex, "cannot send the request (CAN bus error)", 0);
    const double deadline = bus_.clock().now() + timeout_s_;
    CanFrame response;
    for (;;) {
        const CanStatus status = bus_.receive(response, deadline);
        if (status == CanStatus::Ok) {
            if (response.id != sdoResponseId(node_) || response.rtr) continue;
            if (response.dlc != 8) fail(index, subindex, "malformed response (length != 8)", 0);
            if (sdo::commandSpecifier(response) == sdo::kAbort) {
                const std::uint32_t code = sdo::dataWord(response);
                fail(index, subindex,
                     fmt::format("aborted by the drive: 0x{:08X} {}", code,
                                 sdo::abortCodeText(code)),
                     code);
            }
            return response;
        }
        if (status != CanStatus::WouldBlock)
            fail(index, subindex, "CAN bus error while waiting", 0);
        if (bus_.clock().now() >= deadline) {
            bus_.send(sdo::abortFrame(sdoRequestId(node_), index, subindex, sdo::kAbortTimeout));
            fail(index, subindex, fmt::format("no response within {:.0f} ms", timeout_s_ * 1000.0),
                 sdo::kAbortTimeout);
        }
    }
}

void SdoClient::download(std::uint16_t index, std::uint8_t subindex,
                         std::span<const std::uint8_t> data) {
    const std::uint32_t to_server = sdoRequestId(node_);
    const int size = static_cast<int>(data.size());
    auto expect = [&](const CanFrame& r, std::uint8_t scs) {
        if (sdo::commandSpecifier(r) != scs) fail(index, subindex, "unexpected response", 0);
    };
    if (size >= 1 && size <= 4) {
        const CanFrame r = exchange(
            sdo::expeditedDownload(to_server, index, subindex, data.data(), size), index, subindex);
        expect(r, sdo::kScsInitiateDownload);
        return;
    }
    expect(exchange(sdo::segmentedDownloadInitiate(to_server, index, subindex,
                                                   static_cast<std::uint32_t>(size)),
                    index, subindex),
           sdo::kScsInitiateDownload);
    bool toggle = false;
    for (int offset = 0; offset < size || size == 0; offset += 7) {
        const int chunk = std::min(7, size - offset);
        const bool last = offset + chunk >= size;
        const CanFrame r =
            exchange(sdo::downloadSegment(to_server, toggle, data.data() + offset, chunk, last),
                     index, subindex);
        expect(r, sdo::kScsDownloadSegment);
        if (((r.data[0] & 0x10) != 0) != toggle) fail(index, subindex, "toggle bit error", 0);
        toggle = !toggle;
        if (last) break;
    }
}

std::vector<std::uint8_t> SdoClient::upload(std::uint16_t index, std::uint8_t subindex) {
    const std::uint32_t to_server = sdoRequestId(node_);
    const CanFrame r = exchange(sdo::uploadInitiate(to_server, index, subindex), index, subindex);
    if (sdo::commandSpecifier(r) != sdo::kScsInitiateUpload) {
        fail(index, subindex, "unexpected response", 0);
    }
    const bool expedited = (r.data[0] & 0x02) != 0;
    const bool size_given = (r.data[0] & 0x01) != 0;
    if (expedited) {
        const int size = size_given ? 4 - ((r.data[0] >> 2) & 0x03) : 4;
        return {r.data.begin() + 4, r.data.begin() + 4 + size};
    }
    const std::uint32_t announced = size_given ? sdo::dataWord(r) : 0;
    std::vector<std::uint8_t> out;
    out.reserve(announced);
    bool toggle = false;
    for (;;) {
        const CanFrame s = exchange(sdo::uploadSegmentRequest(to_server, toggle), index, subindex);
        if (sdo::commandSpecifier(s) != sdo::kScsUploadSegment) {
            fail(index, subindex, "unexpected segment response", 0);
        }
        if (((s.data[0] & 0x10) != 0) != toggle) fail(index, subindex, "toggle bit error", 0);
        const int chunk = 7 - ((s.data[0] >> 1) & 0x07);
        out.insert(out.end(), s.data.begin() + 1, s.data.begin() + 1 + chunk);
        if ((s.data[0] & 0x01) != 0) break;
        toggle = !toggle;
        if (out.size() > 4096) fail(index, subindex, "segmented upload longer than 4096 bytes", 0);
    }
    if (size_given && out.size() != announced) {
        fail(index, subindex,
             fmt::format("received {} bytes, the server announced {}", out.size(), announced), 0);
    }
    return out;
}

void SdoClient::writeU8(std::uint16_t index, std::uint8_t subindex, std::uint8_t value) {
    download(index, subindex, littleEndian(value, 1));
}
void SdoClient::writeU16(std::uint16_t index, std::uint8_t subindex, std::uint16_t value) {
    download(index, subindex, littleEndian(value, 2));
}
void SdoClient::writeU32(std::uint16_t index, std::uint8_t subindex, std::uint32_t value) {
    download(index, subindex, littleEndian(value, 4));
}
void SdoClient::writeI8(std::uint16_t index, std::uint8_t subindex, std::int8_t value) {
    download(index, subindex, littleEndian(static_cast<std::uint8_t>(value), 1));
}

std::uint32_t SdoClient::readUnsigned(std::uint16_t index, std::uint8_t subindex, int bytes) {
    const std::vector<std::uint8_t> data = upload(index, subindex);
    if (static_cast<int>(data.size()) != bytes) {
        fail(index, subindex, fmt::format("expected {} bytes, got {}", bytes, data.size()), 0);
    }
    std::uint32_t value = 0;
    for (int b = 0; b < bytes; ++b) value |= std::uint32_t{data[b]} << (8 * b);
    return value;
}

std::string SdoClient::readString(std::uint16_t index, std::uint8_t subindex) {
    const std::vector<std::uint8_t> data = upload(index, subindex);
    std::string text(data.begin(), data.end());
    if (const auto nul = text.find('\0'); nul != std::string::npos) text.resize(nul);
    return text;
}

}  // namespace exo::hal::canopen
