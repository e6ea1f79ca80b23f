// The first pass of the contact kernel (pairwise_contact_law.hpp): which
// listed pairs touch. For pairs [first, first + count) of the list, each pair
// (i, j) with j's periodic image shifted by (s_x L_x, s_y L_y, 0):
//     b = x_j + shift - x_i,  touching when |b|^2 <= (r_i + r_j)^2
// (delta = 0 counts: a dashpot acts from first contact). The touching pairs go,
// compressed and in pair order, into the lanes of a TouchingPairs with their
// offset, particles, b, |b|^2 and r_i + r_j, so that the force pass loads them
// without gathers. A pair that has just separated (loaded, no longer
// touching) has its history and force cleared; `loaded` becomes "touching".
//
// Two forms with the same arithmetic, operation for operation as GCC 12
// compiles the scalar loop (b_x, b_y with one fused multiply-add each, |b|^2 as
// fma(b_z, b_z, fma(b_x, b_x, b_y b_y))), so they give the same bits:
//   - listTouchingPairsScalar: one pair at a time, without a branch on which
//     pair touches (every pair is written at the next free lane, which only a
//     touching one keeps);
//   - with AVX-512F/VL/BW, listTouchingPairs does 8 pairs per instruction
//     (gathered positions and radii, compress stores; the compiler does not
//     vectorise a compaction, and its own vector form of the scalar loop, with
//     gathers, was slower than it). Elsewhere listTouchingPairs is the scalar
//     loop. test_touching_pairs.cpp checks the two against each other bit for bit.
#pragma once

#include <cstddef>
#include <cstdint>

#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512BW__)
#include <immintrin.h>
#define BEDLOAD_AVX512_LISTING 1
#else
#define BEDLOAD_AVX512_LISTING 0
#endif

#include "bedload/core/vec3.hpp"
#include "bedload/data/particles.hpp"
#include "bedload/interfaces/contact_law.hpp"

namespace bedload {

// The touching pairs of one batch of listed pairs, one per lane.
struct TouchingPairs {
  static constexpr std::size_t kBatch = 128;  // pairs per batch, a multiple of 8
  alignas(64) std::int32_t offset[kBatch], i[kBatch], j[kBatch];  // offset: the pair's index from `first`
  alignas(64) double bx[kBatch], by[kBatch], bz[kBatch], distance_squared[kBatch], reach[kBatch];
};

// A pair that has just separated: no history, no force.
inline void clearPair(ContactPairs& pairs, std::size_t c) {
  pairs.history.col(static_cast<Eigen::Index>(c)).setZero();
  pairs.force.col(static_cast<Eigen::Index>(c)).setZero();
}

// The touching pairs of [first, first + count), count <= kBatch, one at a time.
// Returns how many touch.
inline std::size_t listTouchingPairsScalar(const Particles& p, ContactPairs& pairs, std::size_t first,
                                           std::size_t count, TouchingPairs& batch) {
  const double* x = p.position.data();
  const double* radius = p.radius.data();
  const double lx = p.box.length_x, ly = p.box.length_y;
  std::size_t touching = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t c = first + k;
    const std::ptrdiff_t i = pairs.first[c], j = pairs.second[c];
    const Vec3 branch = Vec3::at(x, j) + Vec3{pairs.shift_x[c] * lx, pairs.shift_y[c] * ly, 0.0} - Vec3::at(x, i);
    const double distance_squared = squaredNorm(branch), reach = radius[i] + radius[j];
    batch.offset[touching] = static_cast<std::int32_t>(k);
    batch.i[touching] = static_cast<std::int32_t>(i);
    batch.j[touching] = static_cast<std::int32_t>(j);
    batch.bx[touching] = branch.x;
    batch.by[touching] = branch.y;
    batch.bz[touching] = branch.z;
    batch.distance_squared[touching] = distance_squared;
    batch.reach[touching] = reach;
    const bool touches = distance_squared <= reach * reach;
    touching += touches ? 1 : 0;
    const bool separated = !touches & (pairs.loaded[c] != 0);
    pairs.loaded[c] = touches ? 1 : 0;
    if (separated) clearPair(pairs, c);
  }
  return touching;
}

#if BEDLOAD_AVX512_LISTING
// The same, 8 pairs per instruction.
inline std::size_t listTouchingPairs(const Particles& p, ContactPairs& pairs, std::size_t first, std::size_t count,
                                     TouchingPairs& batch) {
  const double* x = p.position.data();
  const double* radius = p.radius.data();
  const __m512d lx = _mm512_set1_pd(p.box.length_x), ly = _mm512_set1_pd(p.box.length_y);
  const __m256i lane_index = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  std::size_t touching = 0;
  for (std::size_t k = 0; k < count; k += 8) {
    const std::size_t c = first + k;
    const auto valid = static_cast<__mmask8>(count - k >= 8 ? 0xFF : (1u << (count - k)) - 1u);
    const __m256i i = _mm256_maskz_loadu_epi32(valid, pairs.first.data() + c);
    const __m256i j = _mm256_maskz_loadu_epi32(valid, pairs.second.data() + c);
    const __m256i i3 = _mm256_add_epi32(_mm256_slli_epi32(i, 1), i), j3 = _mm256_add_epi32(_mm256_slli_epi32(j, 1), j);
    const __m512d sx = _mm512_cvtepi32_pd(_mm256_cvtepi8_epi32(_mm_maskz_loadu_epi8(valid, pairs.shift_x.data() + c)));
    const __m512d sy = _mm512_cvtepi32_pd(_mm256_cvtepi8_epi32(_mm_maskz_loadu_epi8(valid, pairs.shift_y.data() + c)));
    const __m512d bx = _mm512_sub_pd(_mm512_fmadd_pd(sx, lx, _mm512_i32gather_pd(j3, x, 8)), _mm512_i32gather_pd(i3, x, 8));
    const __m512d by =
        _mm512_sub_pd(_mm512_fmadd_pd(sy, ly, _mm512_i32gather_pd(j3, x + 1, 8)), _mm512_i32gather_pd(i3, x + 1, 8));
    const __m512d bz = _mm512_sub_pd(_mm512_i32gather_pd(j3, x + 2, 8), _mm512_i32gather_pd(i3, x + 2, 8));
    const __m512d distance_squared = _mm512_fmadd_pd(bz, bz, _mm512_fmadd_pd(bx, bx, _mm512_mul_pd(by, by)));
    const __m512d reach = _mm512_add_pd(_mm512_i32gather_pd(i, radius, 8), _mm512_i32gather_pd(j, radius, 8));
    const __mmask8 touches =
        _mm512_mask_cmp_pd_mask(valid, distance_squared, _mm512_mul_pd(reach, reach), _CMP_LE_OQ);
    // Lanes [touching, touching + 8) are written; touching <= k keeps them inside the batch.
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(batch.offset + touching),
                        _mm256_maskz_compress_epi32(touches, _mm256_add_epi32(lane_index, _mm256_set1_epi32(static_cast<int>(k)))));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(batch.i + touching), _mm256_maskz_compress_epi32(touches, i));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(batch.j + touching), _mm256_maskz_compress_epi32(touches, j));
    _mm512_storeu_pd(batch.bx + touching, _mm512_maskz_compress_pd(touches, bx));
    _mm512_storeu_pd(batch.by + touching, _mm512_maskz_compress_pd(touches, by));
    _mm512_storeu_pd(batch.bz + touching, _mm512_maskz_compress_pd(touches, bz));
    _mm512_storeu_pd(batch.distance_squared + touching, _mm512_maskz_compress_pd(touches, distance_squared));
    _mm512_storeu_pd(batch.reach + touching, _mm512_maskz_compress_pd(touches, reach));
    touching += static_cast<std::size_t>(__builtin_popcount(touches));
    const __m128i was_loaded = _mm_maskz_loadu_epi8(valid, pairs.loaded.data() + c);
    _mm_mask_storeu_epi8(pairs.loaded.data() + c, valid, _mm_maskz_set1_epi8(touches, 1));
    unsigned separated = _mm_test_epi8_mask(was_loaded, was_loaded) & valid & ~static_cast<unsigned>(touches);
    for (; separated != 0; separated &= separated - 1) clearPair(pairs, c + static_cast<std::size_t>(__builtin_ctz(separated)));
  }
  return touching;
}
#else
inline std::size_t listTouchingPairs(const Particles& p, ContactPairs& pairs, std::size_t first, std::size_t count,
                                     TouchingPairs& batch) {
  return listTouchingPairsScalar(p, pairs, first, count, batch);
}
#endif

}  // namespace bedload
