// The hand-written containers and solvers under the engines, against plain
// references: Open_hash_map (the front's face and edge tables) against
// std::unordered_map, Dynamic_box_octree (the front's overlap search) against
// a brute-force scan, deepest_kernel_point() (the pocket fill's linear
// program) on shapes whose answer is known, and the soup topology (edge uses
// and fans, asked by the input validation, the fronts and check_mesh()) on
// surfaces whose defects are known.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Kernel_point.h>
#include <CGAL/Semistructured_mesh_3/internal/Buffer_allocator.h>
#include <CGAL/Semistructured_mesh_3/internal/Advancing_front/Open_hash_map.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Dynamic_box_octree.h>
#include <CGAL/Semistructured_mesh_3/internal/Geometry/Soup_topology.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <unordered_map>
#include <vector>

namespace I = CGAL::Semistructured_mesh_3::internal;

namespace {

struct Mixed_hash
{
  std::uint64_t operator()(std::uint64_t k) const
  {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return k;
  }
};

/// Sends every key to one of the last four slots of the table, whatever its size: long probe runs that
/// wrap around its end.
struct Colliding_hash
{
  std::uint64_t operator()(std::uint64_t k) const { return ~std::uint64_t(0) - k % 4; }
};

template <class Hash> void compare_with_unordered_map(std::uint32_t seed, std::uint64_t key_range, int operations)
{
  I::Open_hash_map<std::uint64_t, std::int32_t, Hash, -1> map;
  std::unordered_map<std::uint64_t, std::int32_t> reference;
  std::mt19937_64 random(seed);
  for(int op = 0; op < operations; ++op) {
    const std::uint64_t key = random() % key_range;
    switch(random() % 3) {
    case 0:
    case 1: {
      const std::int32_t value = std::int32_t(random() % 1000000);
      map.insert_or_assign(key, value);
      reference[key] = value;
      break;
    }
    default:
      map.erase(key);
      reference.erase(key);
    }
    ASSERT_EQ(map.size(), reference.size()) << "after operation " << op;
    if(op % 97 == 0)
      for(std::uint64_t k = 0; k < key_range; ++k) {
        const auto found = reference.find(k);
        ASSERT_EQ(map.find(k), found == reference.end() ? -1 : found->second) << "key " << k << " after " << op;
      }
  }
  map.clear();
  EXPECT_EQ(map.size(), 0u);
  for(std::uint64_t k = 0; k < key_range; ++k)
    EXPECT_EQ(map.find(k), -1);
}

} // namespace

// Large buffers are aligned to huge pages; small ones come from operator new; both keep what is written,
// through growth (which moves the elements) and copies.
TEST(BufferAllocator, LargeBuffersAreAlignedToHugePagesAndKeepTheirElements)
{
  using Allocator = CGAL::Semistructured_mesh_3::internal::Buffer_allocator<std::uint64_t>;
  CGAL::Semistructured_mesh_3::internal::Buffer<std::uint64_t> small(1000), large;
  for(std::size_t i = 0; i < small.size(); ++i)
    small[i] = i * 3;
  const std::size_t n = Allocator::huge_page_threshold / sizeof(std::uint64_t) + 12345;
  large.resize(n);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(large.data()) % Allocator::huge_page, std::uintptr_t(0));
  for(std::size_t i = 0; i < n; ++i)
    large[i] = i * i;
  large.push_back(7); // grows: a new block, the elements moved
  for(std::size_t i = 0; i < n; i += 997)
    ASSERT_EQ(large[i], std::uint64_t(i * i)) << i;
  EXPECT_EQ(large.back(), std::uint64_t(7));
  const auto copy = large;
  EXPECT_EQ(copy, large);
  for(std::size_t i = 0; i < small.size(); ++i)
    ASSERT_EQ(small[i], std::uint64_t(i * 3));
  large.clear();
  large.shrink_to_fit();
  EXPECT_EQ(large.capacity(), std::size_t(0));
}

TEST(OpenHashMap, AgreesWithUnorderedMapThroughInsertsErasesAndGrowth)
{
  compare_with_unordered_map<Mixed_hash>(1, 5000, 40000); // grows from 16 slots to thousands
  compare_with_unordered_map<Mixed_hash>(2, 40, 20000);   // a small table, churned
}

TEST(OpenHashMap, BackwardShiftKeepsLongCollidingRunsFindable)
{
  // every key on one of four homes, the table wrapping around: erasing from the middle of a run must
  // move later entries back without losing any
  compare_with_unordered_map<Colliding_hash>(3, 300, 20000);
}

TEST(OpenHashMap, AssigningAKeyTwiceKeepsOneEntry)
{
  I::Open_hash_map<std::uint64_t, std::int32_t, Mixed_hash, -1> map;
  map.insert_or_assign(7, 1);
  map.insert_or_assign(7, 2);
  EXPECT_EQ(map.size(), 1u);
  EXPECT_EQ(map.find(7), 2);
  map.erase(8); // absent: nothing happens
  EXPECT_EQ(map.size(), 1u);
  map.erase(7);
  EXPECT_EQ(map.find(7), -1);
  EXPECT_EQ(map.size(), 0u);
}

namespace {

I::Box_3 random_box(std::mt19937& random, double domain, double largest)
{
  std::uniform_real_distribution<double> where(0, domain), size(0, largest);
  I::Box_3 b;
  for(int i = 0; i < 3; ++i) {
    b.min[std::size_t(i)] = where(random);
    b.max[std::size_t(i)] = b.min[std::size_t(i)] + size(random);
  }
  return b;
}

} // namespace

TEST(DynamicBoxOctree, FindsExactlyTheOverlappingBoxesThroughInsertsAndRemovals)
{
  std::mt19937 random(11);
  I::Dynamic_box_octree tree;
  I::Box_3 domain;
  domain.max = {{10, 10, 10}};
  tree.reset(domain);
  std::vector<I::Box_3> boxes;
  std::vector<bool> stored;
  // boxes of every size, from points to half the domain, some sticking out of it
  for(int round = 0; round < 3000; ++round) {
    const bool add = boxes.empty() || random() % 3 != 0;
    if(add) {
      const double largest = round % 10 == 0 ? 5.0 : round % 3 == 0 ? 0.0 : 0.3;
      boxes.push_back(random_box(random, 10.5, largest));
      stored.push_back(true);
      tree.insert(I::Dynamic_box_octree::Id(boxes.size() - 1), boxes.back());
    } else {
      const std::size_t id = random() % boxes.size();
      if(stored[id]) {
        tree.remove(I::Dynamic_box_octree::Id(id));
        stored[id] = false;
      }
    }
    if(round % 50 != 0)
      continue;
    std::size_t count = 0;
    for(bool s : stored)
      count += s ? 1 : 0;
    ASSERT_EQ(tree.size(), count);
    for(int q = 0; q < 20; ++q) {
      const I::Box_3 query = random_box(random, 10, q % 5 == 0 ? 4.0 : 0.5);
      std::set<std::size_t> found, expected;
      tree.for_each_overlapping(query, [&](I::Dynamic_box_octree::Id id) { found.insert(id); });
      for(std::size_t id = 0; id < boxes.size(); ++id)
        if(stored[id] && boxes[id].overlaps(query))
          expected.insert(id);
      ASSERT_EQ(found, expected) << "round " << round << ", query " << q;
    }
  }
}

TEST(DynamicBoxOctree, TouchingBoxesOverlapAndResetEmptiesTheTree)
{
  I::Box_3 a, b;
  a.max = {{1, 1, 1}};
  b.min = {{1, 0, 0}}; // shares the face x = 1
  b.max = {{2, 1, 1}};
  EXPECT_TRUE(a.overlaps(b)) << "closed boxes: touching counts";
  I::Dynamic_box_octree tree;
  I::Box_3 domain;
  domain.max = {{2, 2, 2}};
  tree.reset(domain);
  tree.insert(0, a);
  std::vector<I::Dynamic_box_octree::Id> found;
  tree.for_each_overlapping(b, [&](I::Dynamic_box_octree::Id id) { found.push_back(id); });
  EXPECT_EQ(found, std::vector<I::Dynamic_box_octree::Id>{0});
  tree.reset(domain);
  EXPECT_EQ(tree.size(), 0u);
  found.clear();
  tree.for_each_overlapping(b, [&](I::Dynamic_box_octree::Id id) { found.push_back(id); });
  EXPECT_TRUE(found.empty());
}

namespace {

/// The outward unit normals and offsets of the faces of a convex polyhedron given by (normal, point) pairs.
void add_plane(std::vector<I::Vector_3d>& normals, std::vector<double>& offsets, I::Vector_3d n, I::Vector_3d p)
{
  const double length = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  n = n * (1 / length);
  normals.push_back(n);
  offsets.push_back(n.x * p.x + n.y * p.y + n.z * p.z);
}

} // namespace

TEST(KernelPoint, TheDeepestPointOfABoxIsItsCentre)
{
  std::vector<I::Vector_3d> normals;
  std::vector<double> offsets;
  // the box [0,4] x [0,2] x [0,6]: the deepest points are on the segment x = 1..3 at y = 1, depth 1
  add_plane(normals, offsets, {1, 0, 0}, {4, 0, 0});
  add_plane(normals, offsets, {-1, 0, 0}, {0, 0, 0});
  add_plane(normals, offsets, {0, 1, 0}, {0, 2, 0});
  add_plane(normals, offsets, {0, -1, 0}, {0, 0, 0});
  add_plane(normals, offsets, {0, 0, 1}, {0, 0, 6});
  add_plane(normals, offsets, {0, 0, -1}, {0, 0, 0});
  const I::Kernel_point k = I::deepest_kernel_point(normals, offsets);
  ASSERT_TRUE(k.found);
  EXPECT_NEAR(k.depth, 1, 1e-12);
  EXPECT_NEAR(k.point.y, 1, 1e-12);
  EXPECT_GE(k.point.x, 1 - 1e-12);
  EXPECT_LE(k.point.x, 3 + 1e-12);
  EXPECT_GE(k.point.z, 1 - 1e-12);
  EXPECT_LE(k.point.z, 5 + 1e-12);
}

TEST(KernelPoint, TheDeepestPointOfATetrahedronIsItsIncentre)
{
  // the corner tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1): inradius 1 / (3 + sqrt 3), incentre (r, r, r)
  std::vector<I::Vector_3d> normals;
  std::vector<double> offsets;
  add_plane(normals, offsets, {-1, 0, 0}, {0, 0, 0});
  add_plane(normals, offsets, {0, -1, 0}, {0, 0, 0});
  add_plane(normals, offsets, {0, 0, -1}, {0, 0, 0});
  add_plane(normals, offsets, {1, 1, 1}, {1, 0, 0});
  const I::Kernel_point k = I::deepest_kernel_point(normals, offsets);
  ASSERT_TRUE(k.found);
  const double r = 1 / (3 + std::sqrt(3.0));
  EXPECT_NEAR(k.depth, r, 1e-12);
  EXPECT_NEAR(k.point.x, r, 1e-12);
  EXPECT_NEAR(k.point.y, r, 1e-12);
  EXPECT_NEAR(k.point.z, r, 1e-12);
}

TEST(KernelPoint, AnEmptyKernelHasANegativeDepthAndTooFewFacesNoAnswer)
{
  // x <= 0 and x >= 1 cannot both hold: the deepest point is half a unit outside both
  std::vector<I::Vector_3d> normals;
  std::vector<double> offsets;
  add_plane(normals, offsets, {1, 0, 0}, {0, 0, 0});
  add_plane(normals, offsets, {-1, 0, 0}, {1, 0, 0});
  add_plane(normals, offsets, {0, 1, 0}, {0, 1, 0});
  add_plane(normals, offsets, {0, -1, 0}, {0, -1, 0});
  add_plane(normals, offsets, {0, 0, 1}, {0, 0, 1});
  add_plane(normals, offsets, {0, 0, -1}, {0, 0, -1});
  const I::Kernel_point k = I::deepest_kernel_point(normals, offsets);
  ASSERT_TRUE(k.found);
  EXPECT_NEAR(k.depth, -0.5, 1e-12);
  EXPECT_NEAR(k.point.x, 0.5, 1e-12);
  normals.resize(3);
  offsets.resize(3);
  EXPECT_FALSE(I::deepest_kernel_point(normals, offsets).found) << "three planes bound no pocket";
}

namespace {

using Triangles = std::vector<std::array<std::uint32_t, 3>>;

// The boundary of a tetrahedron on vertices a..a+3, oriented consistently.
void add_tetrahedron(Triangles& t, std::uint32_t a)
{
  t.push_back({{a + 1, a + 2, a + 3}});
  t.push_back({{a, a + 3, a + 2}});
  t.push_back({{a, a + 1, a + 3}});
  t.push_back({{a, a + 2, a + 1}});
}

struct Edge_counts
{
  std::size_t edges = 0, twice_opposite = 0, twice_same = 0, once = 0, more = 0;
};

Edge_counts count_edges(const I::Soup_edge_uses<std::uint32_t>& uses)
{
  Edge_counts c;
  uses.for_each_edge([&](const auto* use, const auto* end) {
    ++c.edges;
    EXPECT_LT(use->low, use->high);
    for(const auto* u = use + 1; u < end; ++u)
      EXPECT_TRUE(u->low == use->low && u->high == use->high && u[-1].face < u->face);
    if(end - use == 1)
      ++c.once;
    else if(end - use > 2)
      ++c.more;
    else if(use[0].forward == use[1].forward)
      ++c.twice_same;
    else
      ++c.twice_opposite;
  });
  return c;
}

} // namespace

TEST(SoupTopology, AClosedSurfaceUsesEveryEdgeTwiceInOppositeDirections)
{
  Triangles t;
  add_tetrahedron(t, 0);
  const I::Soup_edge_uses<std::uint32_t> uses(t);
  const Edge_counts c = count_edges(uses);
  EXPECT_EQ(c.edges, 6u);
  EXPECT_EQ(c.twice_opposite, 6u);
  EXPECT_TRUE(I::pinched_vertices(t, uses).empty());

  // One face flipped: its three edges are used twice in the same direction.
  std::swap(t[0][1], t[0][2]);
  const Edge_counts flipped = count_edges(I::Soup_edge_uses<std::uint32_t>(t));
  EXPECT_EQ(flipped.twice_same, 3u);
  EXPECT_EQ(flipped.twice_opposite, 3u);

  // One face removed: three boundary edges; a fourth triangle on an edge: non-manifold.
  Triangles open(t.begin() + 1, t.end());
  EXPECT_EQ(count_edges(I::Soup_edge_uses<std::uint32_t>(open)).once, 3u);
  Triangles fin = t;
  fin.push_back({{0, 1, 7}});
  EXPECT_EQ(count_edges(I::Soup_edge_uses<std::uint32_t>(fin)).more, 1u);
}

TEST(SoupTopology, TwoClosedSurfacesThroughOneVertexArePinchedThereOnly)
{
  // Tetrahedra on 0..3 and 3..6 share vertex 3 only.
  Triangles t;
  add_tetrahedron(t, 0);
  add_tetrahedron(t, 3);
  const I::Soup_edge_uses<std::uint32_t> uses(t);
  EXPECT_EQ(count_edges(uses).twice_opposite, 12u);
  const std::vector<I::Pinched_vertex> pinched = I::pinched_vertices(t, uses);
  ASSERT_EQ(pinched.size(), 1u);
  EXPECT_EQ(pinched[0].vertex, 3u);
  EXPECT_EQ(pinched[0].fans, 2u);
  EXPECT_EQ(pinched[0].triangle, 0u); // the first triangle at vertex 3

  // Polygons of any size: a cube's six quadrilaterals are closed.
  const std::vector<std::array<std::uint32_t, 4>> cube{
    {{0, 3, 2, 1}}, {{4, 5, 6, 7}}, {{0, 1, 5, 4}}, {{1, 2, 6, 5}}, {{2, 3, 7, 6}}, {{3, 0, 4, 7}}};
  const Edge_counts c = count_edges(I::Soup_edge_uses<std::uint32_t>(cube));
  EXPECT_EQ(c.edges, 12u);
  EXPECT_EQ(c.twice_opposite, 12u);
}
