#include "internal/image_reduce.hpp"

#include <algorithm>

namespace deck::internal {
namespace {

// Sum of K consecutive accumulator entries per output pixel, rounded mean. K fixed at compile
// time for the common factors so that the loops unroll.
template <int K>
void ReduceRowFixed(const std::uint16_t* __restrict acc, std::uint8_t* __restrict o, int wo) {
  constexpr std::uint32_t kArea = K * K;
  constexpr std::uint32_t kMul = (65536u + kArea / 2) / kArea;
  for (int x = 0; x < wo; ++x) {
    std::uint32_t s = 0;
    for (int d = 0; d < K; ++d) s += acc[K * x + d];
    o[x] = static_cast<std::uint8_t>(std::min<std::uint32_t>(255u, (s * kMul + 32768u) >> 16));
  }
}

void ReduceRow(const std::uint16_t* acc, std::uint8_t* o, int wo, int k) {
  switch (k) {
    case 2:
      return ReduceRowFixed<2>(acc, o, wo);
    case 3:
      return ReduceRowFixed<3>(acc, o, wo);
    case 4:
      return ReduceRowFixed<4>(acc, o, wo);
    case 6:
      return ReduceRowFixed<6>(acc, o, wo);
    default:
      break;
  }
  const std::uint32_t area = static_cast<std::uint32_t>(k * k);
  for (int x = 0; x < wo; ++x) {
    std::uint32_t s = 0;
    for (int d = 0; d < k; ++d) s += acc[k * x + d];
    o[x] = static_cast<std::uint8_t>((s + area / 2) / area);
  }
}

void AddRow(const std::uint8_t* __restrict r, std::uint16_t* __restrict acc, int n) {
  for (int x = 0; x < n; ++x) acc[x] = static_cast<std::uint16_t>(acc[x] + r[x]);
}
void SetRow(const std::uint8_t* __restrict r, std::uint16_t* __restrict acc, int n) {
  for (int x = 0; x < n; ++x) acc[x] = r[x];
}

}  // namespace

ImageView BoxReduce(const ImageView& image, const RectI& roi, int factor, ReduceBuffers* buf) {
  const int k = std::max(1, std::min(16, factor));
  const int wo = roi.width / k, ho = roi.height / k;
  if (wo < 1 || ho < 1) return ImageView();
  const int wi = wo * k;
  if (buf->out.size() < static_cast<size_t>(wo) * ho) buf->out.resize(static_cast<size_t>(wo) * ho);
  if (buf->acc.size() < static_cast<size_t>(wi)) buf->acc.resize(static_cast<size_t>(wi));
  std::uint16_t* acc = buf->acc.data();
  for (int y = 0; y < ho; ++y) {
    const int y0 = roi.y + k * y;
    SetRow(image.row(y0) + roi.x, acc, wi);
    for (int d = 1; d < k; ++d) AddRow(image.row(y0 + d) + roi.x, acc, wi);
    ReduceRow(acc, buf->out.data() + static_cast<size_t>(y) * wo, wo, k);
  }
  return ImageView(buf->out.data(), wo, ho, wo);
}

}  // namespace deck::internal
