#include "stride/io/writer.hpp"

#include <poll.h>
#include <sys/uio.h>
#include <unistd.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <vector>

#include "stride/io/error.hpp"
#include "stride/io/json_writer.hpp"

namespace stride::io {

namespace {
// A tick of the full loop (every small frame of a tick) fits; bigger frames bypass it.
constexpr std::size_t kFlushThreshold = 256 * 1024;
constexpr std::size_t kBigFrame = 64 * 1024;
}  // namespace

struct Writer::Compressor {
  ZSTD_CCtx* cctx = nullptr;
  std::vector<std::uint8_t> out = std::vector<std::uint8_t>(ZSTD_CStreamOutSize());
  bool finished = false;
  ~Compressor() { ZSTD_freeCCtx(cctx); }
};

Writer::Writer(int fd, Encoding encoding) : fd_(fd), encoding_(encoding) {
  buffer_.reserve(kFlushThreshold * 2);
}

Writer::~Writer() {
  try {
    finish();
  } catch (const std::exception&) {
    // Nothing sensible to do while unwinding; callers that care finish explicitly.
  }
}

void Writer::compress(int level) {
  auto z = std::make_unique<Compressor>();
  z->cctx = ZSTD_createCCtx();
  if (z->cctx == nullptr) throw std::bad_alloc();
  ZSTD_CCtx_setParameter(z->cctx, ZSTD_c_compressionLevel, level);
  ZSTD_CCtx_setParameter(z->cctx, ZSTD_c_checksumFlag, 1);
  // One worker thread: compression overlaps the writer's own work (simulate's physics) on a
  // second core. The output depends on the parameters only, not on timing.
  ZSTD_CCtx_setParameter(z->cctx, ZSTD_c_nbWorkers, 1);
  zstd_ = std::move(z);
}

void Writer::storeDeltas() {
  if (encoding_ == Encoding::Binary) delta_ = std::make_unique<DeltaEncoder>();
}

void Writer::write(const Frame& frame) {
  ++frames_;
  if (encoding_ == Encoding::Json) {
    if (frame.origin() == Encoding::Json) {
      buffer_ += frame.json();
    } else {
      appendJson(frame.root(), buffer_);
    }
    buffer_ += '\n';
    flushIfFull();
    return;
  }
  if (delta_ && DeltaEncoder::applies(frame)) {
    delta_->encode(frame, delta_bytes_);
    writeBinary({delta_bytes_.data(), delta_bytes_.size()});
    return;
  }
  writeBinary(frame.bytes());
}

void Writer::writeBinary(std::span<const std::uint8_t> bytes) {
  if (bytes.size() >= kBigFrame) {
    // The frames before it and the frame itself in one call, without copying the frame.
    std::string pending;
    pending.swap(buffer_);
    try {
      send(reinterpret_cast<const std::uint8_t*>(pending.data()), pending.size(), bytes.data(),
           bytes.size());
    } catch (...) {
      buffer_.clear();  // dropped, as by flush()
      throw;
    }
    pending.clear();
    buffer_.swap(pending);  // keep the allocation
    return;
  }
  buffer_.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  flushIfFull();
}

void Writer::writeRaw(std::string_view bytes) {
  buffer_ += bytes;
  flushIfFull();
}

void Writer::flushIfFull() {
  if (buffer_.size() >= kFlushThreshold) flush();
}

void Writer::flush() {
  if (buffer_.empty()) return;
  // Clear first: after a failed write the buffer is dropped, not retried by the destructor.
  std::string pending;
  pending.swap(buffer_);
  try {
    send(reinterpret_cast<const std::uint8_t*>(pending.data()), pending.size());
  } catch (...) {
    buffer_.clear();
    throw;
  }
  pending.clear();
  buffer_.swap(pending);  // keep the allocation
}

void Writer::finish() {
  flush();
  if (!zstd_ || zstd_->finished) return;
  zstd_->finished = true;
  ZSTD_inBuffer in{nullptr, 0, 0};
  std::size_t left;
  do {
    ZSTD_outBuffer out{zstd_->out.data(), zstd_->out.size(), 0};
    left = ZSTD_compressStream2(zstd_->cctx, &out, &in, ZSTD_e_end);
    if (ZSTD_isError(left)) throw OutputError(std::string("zstd: ") + ZSTD_getErrorName(left), EIO);
    writeAll(zstd_->out.data(), out.pos);
  } while (left != 0);
}

// The stream's bytes (data, then more): compressed when asked, then written.
void Writer::send(const std::uint8_t* data, std::size_t n, const std::uint8_t* more,
                  std::size_t more_n) {
  bytes_ += n + more_n;
  if (!zstd_) {
    writeAll(data, n, more, more_n);
    return;
  }
  if (zstd_->finished) throw OutputError("write after the end of the compressed stream", EIO);
  for (const auto& [p, len] : {std::pair{data, n}, std::pair{more, more_n}}) {
    ZSTD_inBuffer in{p, len, 0};
    while (in.pos < in.size) {
      ZSTD_outBuffer out{zstd_->out.data(), zstd_->out.size(), 0};
      const std::size_t r = ZSTD_compressStream2(zstd_->cctx, &out, &in, ZSTD_e_continue);
      if (ZSTD_isError(r)) throw OutputError(std::string("zstd: ") + ZSTD_getErrorName(r), EIO);
      writeAll(zstd_->out.data(), out.pos);
    }
  }
}

void Writer::waitWritable() {
  const int ms = wait_limit_ ? static_cast<int>(std::ceil(wait_limit_->count() * 1000.0)) : -1;
  pollfd p{fd_, POLLOUT, 0};
  for (;;) {
    const int r = ::poll(&p, 1, ms);
    if (r > 0) return;
    if (r == 0)
      throw OutputError("no progress writing for " + std::to_string(ms) + " ms", ETIMEDOUT);
    if (errno != EINTR)
      throw OutputError(std::string("poll failed: ") + std::strerror(errno), errno);
  }
}

void Writer::writeAll(const std::uint8_t* data, std::size_t n, const std::uint8_t* more,
                      std::size_t more_n) {
  while (n + more_n > 0) {
    iovec v[2] = {{const_cast<std::uint8_t*>(data), n}, {const_cast<std::uint8_t*>(more), more_n}};
    const int count = n == 0 ? 1 : (more_n == 0 ? 1 : 2);
    const ssize_t w = ::writev(fd_, n == 0 ? v + 1 : v, count);
    if (w >= 0) {
      std::size_t done = static_cast<std::size_t>(w);
      const std::size_t first = std::min(done, n);
      data += first;
      n -= first;
      done -= first;
      more += done;
      more_n -= done;
      continue;
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      waitWritable();
      continue;
    }
    throw OutputError(std::string("write failed: ") + std::strerror(errno), errno);
  }
}

}  // namespace stride::io
