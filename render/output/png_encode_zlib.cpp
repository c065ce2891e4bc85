// PNG encoding by stb_image_write with zlib's compress2() as the deflate stage, through
// STBIW_ZLIB_COMPRESS: stb's own deflate is several times slower at 1280x720.
#include <cstdlib>
#include <cstring>
#include <vector>
#include <zlib.h>

#include "png_encoders.h"

namespace {

// The level for the current call; stb passes its own quality (8) which we ignore.
thread_local int tZlibLevel = 1;

// stb_image_write allocates and frees a frame-sized filter buffer per PNG. Fresh multi-MiB
// blocks come from mmap and cost ~1 page fault per 4 KiB (~13 ms of a 720p frame here), so
// freed blocks are kept per thread (at most kMaxCached) and reused by the next PNG.
struct BlockHeader {
  std::size_t capacity;
  std::size_t padding;  // keeps the payload 16-byte aligned
};
constexpr std::size_t kMaxCached = 4;
struct BlockCache {
  std::vector<BlockHeader*> blocks;
  ~BlockCache() {
    for (BlockHeader* b : blocks) std::free(b);
  }
};
thread_local BlockCache tCache;

void* cachedMalloc(std::size_t size) {
  auto& blocks = tCache.blocks;
  std::size_t best = blocks.size();
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (blocks[i]->capacity >= size &&
        (best == blocks.size() || blocks[i]->capacity < blocks[best]->capacity)) {
      best = i;
    }
  }
  if (best != blocks.size()) {
    BlockHeader* block = blocks[best];
    blocks.erase(blocks.begin() + long(best));
    return block + 1;
  }
  auto* block = static_cast<BlockHeader*>(std::malloc(sizeof(BlockHeader) + size));
  if (block == nullptr) return nullptr;
  block->capacity = size;
  return block + 1;
}

void cachedFree(void* p) {
  if (p == nullptr) return;
  BlockHeader* block = static_cast<BlockHeader*>(p) - 1;
  auto& blocks = tCache.blocks;
  if (blocks.size() < kMaxCached) {
    blocks.push_back(block);
    return;
  }
  // Keep the largest blocks: drop the smallest of the cached ones and this one.
  std::size_t smallest = 0;
  for (std::size_t i = 1; i < blocks.size(); ++i) {
    if (blocks[i]->capacity < blocks[smallest]->capacity) smallest = i;
  }
  if (blocks[smallest]->capacity < block->capacity) std::swap(blocks[smallest], block);
  std::free(block);
}

[[maybe_unused]] void* cachedRealloc(void* p, std::size_t size) {  // used by stb's own deflate only
  if (p == nullptr) return cachedMalloc(size);
  BlockHeader* block = static_cast<BlockHeader*>(p) - 1;
  if (block->capacity >= size) return p;
  void* bigger = cachedMalloc(size);
  if (bigger == nullptr) return nullptr;
  std::memcpy(bigger, p, block->capacity);
  cachedFree(p);
  return bigger;
}

}  // namespace

// Called by stb_image_write through STBIW_ZLIB_COMPRESS; stb frees the result with STBIW_FREE.
static unsigned char* gamecamZlibCompress(unsigned char* data, int dataLen, int* outLen,
                                          int /*stbQuality*/) {
  uLongf size = compressBound(static_cast<uLong>(dataLen));
  auto* out = static_cast<unsigned char*>(cachedMalloc(size));
  if (out == nullptr) return nullptr;
  if (compress2(out, &size, data, static_cast<uLong>(dataLen), tZlibLevel) != Z_OK) {
    cachedFree(out);
    return nullptr;
  }
  *outLen = static_cast<int>(size);
  return out;
}

#define STBIW_ZLIB_COMPRESS gamecamZlibCompress
#define STBIW_MALLOC(size) cachedMalloc(size)
#define STBIW_REALLOC(p, size) cachedRealloc(p, size)
#define STBIW_FREE(p) cachedFree(p)
#define STB_IMAGE_WRITE_STATIC  // private copy: another library may link its own stb
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb/stb_image_write.h>

// PNG filter type 0 (None) on every row instead of stb's per-row trial of all five filters:
// with zlib level 1, measured on 720p game-like frames, None gives the smallest files (zlib
// finds the repeated pixels itself) and skips ~25 ms of filter trials per frame.
[[maybe_unused]] static const int kForcedFilter = (stbi_write_force_png_filter = 0);

namespace gamecam::render::detail {

std::vector<std::uint8_t> encodePngZlib(const Image& image, int level) {
  tZlibLevel = level;
  int length = 0;
  unsigned char* png = stbi_write_png_to_mem(image.rgba.data(), image.width * 4, image.width,
                                             image.height, 4, &length);
  if (png == nullptr) return {};
  std::vector<std::uint8_t> bytes(png, png + length);
  cachedFree(png);
  return bytes;
}

}  // namespace gamecam::render::detail
