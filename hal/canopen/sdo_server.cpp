#include "hal/canopen/sdo_server.h"

#include <algorithm>

#include "hal/canopen/cob_id.h"
#include "hal/canopen/sdo_protocol.h"

namespace exo::hal::canopen {

bool SdoServer::handle(const CanFrame& request, CanFrame& response) noexcept {
    if (request.id != sdoRequestId(node_) || request.rtr) return false;
    const std::uint32_t reply_id = sdoResponseId(node_);
    if (request.dlc != 8) {
        response = sdo::abortFrame(reply_id, 0, 0, sdo::kAbortCommand);
        return true;
    }
    const std::uint16_t index = sdo::indexOf(request);
    const std::uint8_t subindex = sdo::subindexOf(request);
    switch (sdo::commandSpecifier(request)) {
        case sdo::kCcsInitiateDownload: {
            const bool expedited = (request.data[0] & 0x02) != 0;
            if (!expedited) {
                response = sdo::abortFrame(reply_id, index, subindex, sdo::kAbortUnsupported);
                return true;
            }
            const bool size_given = (request.data[0] & 0x01) != 0;
            const int size = size_given ? 4 - ((request.data[0] >> 2) & 0x03) : 4;
            const std::uint32_t abort = objects_.write(index, subindex, &request.data[4], size);
            response = abort != 0 ? sdo::abortFrame(reply_id, index, subindex, abort)
                                  : sdo::downloadInitiateResponse(reply_id, index, subindex);
            return true;
        }
        case sdo::kCcsInitiateUpload: {
            int size = 0;
            const std::uint32_t abort = objects_.read(index, subindex, upload_.data(), size);
            if (abort != 0) {
                response = sdo::abortFrame(reply_id, index, subindex, abort);
            } else if (size <= 4) {
                response =
                    sdo::expeditedUploadResponse(reply_id, index, subindex, upload_.data(), size);
                upload_offset_ = -1;
            } else {
                response = sdo::segmentedUploadResponse(reply_id, index, subindex,
                                                        static_cast<std::uint32_t>(size));
                upload_size_ = size;
                upload_offset_ = 0;
                toggle_ = false;
                index_ = index;
                subindex_ = subindex;
            }
            return true;
        }
        case sdo::kCcsUploadSegment: {
            const bool toggle = (request.data[0] & 0x10) != 0;
            if (upload_offset_ < 0) {
                response = sdo::abortFrame(reply_id, index_, subindex_, sdo::kAbortCommand);
            } else if (toggle != toggle_) {
                response = sdo::abortFrame(reply_id, index_, subindex_, sdo::kAbortToggle);
                upload_offset_ = -1;
            } else {
                const int chunk = std::min(7, upload_size_ - upload_offset_);
                const bool last = upload_offset_ + chunk >= upload_size_;
                response = sdo::uploadSegment(reply_id, toggle, upload_.data() + upload_offset_,
                                              chunk, last);
                upload_offset_ = last ? -1 : upload_offset_ + chunk;
                toggle_ = !toggle_;
            }
            return true;
        }
        case sdo::kAbort:
            upload_offset_ = -1;
            return false;  // an abort is not answered
        default:
            response = sdo::abortFrame(reply_id, index, subindex, sdo::kAbortCommand);
            return true;
    }
}

}  // namespace exo::hal::canopen
