// The binary frame the page decodes (docs/web-protocol.md) and the decks as glTF read back by assimp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include "server/gateway/BrowserMessages.hpp"
#include "server/gateway/Glb.hpp"
#include "tests/support/TempFiles.hpp"

using namespace velos;
using namespace velos::gateway;

namespace {

template <typename T>
T at(const std::string& d, std::size_t offset) {
  T v;
  std::memcpy(&v, d.data() + offset, sizeof v);
  return v;
}

AgentState agent(std::uint32_t id, float x, float y, float vx, float vy, std::uint8_t status, std::uint8_t flags) {
  AgentState a;
  a.id(id);
  a.deck(5);
  a.x(x);
  a.y(y);
  a.vx(vx);
  a.vy(vy);
  a.status(status);
  a.flags(flags);
  return a;
}

}  // namespace

TEST(BrowserFrame, HeaderAndAgentsAreWhereTheProtocolSays) {
  client::WholeFrame f;
  f.tick = 1234;
  f.sim_time = 61.7;
  f.stamp_ns = 5'000'000'000ull;
  f.agents = {agent(7, -12.345f, 3.21f, 1.0f, 0.0f, 2, 0), agent(9, 4.0f, -7.999f, 0.0f, -1.0f, 3, 1)};
  const Quantiser q{-5.0f, 0.0f, 0.01f};
  const std::string d = encode_frame(f, q, {{5, 0}});
  ASSERT_EQ(d.size(), kFrameHeaderBytes + 2 * kFrameAgentBytes);
  EXPECT_EQ(at<std::uint32_t>(d, 0), kFrameMagic);
  EXPECT_EQ(at<std::uint32_t>(d, 4), 2u);
  EXPECT_EQ(at<double>(d, 8), 1234.0);
  EXPECT_EQ(at<double>(d, 16), 61.7);
  EXPECT_EQ(at<double>(d, 24), 5000.0);  // ms
  EXPECT_EQ(at<float>(d, 32), -5.0f);
  EXPECT_EQ(at<float>(d, 40), 0.01f);
  const std::size_t a0 = kFrameHeaderBytes, a1 = a0 + kFrameAgentBytes;
  EXPECT_EQ(at<std::uint32_t>(d, a0), 7u);
  // Within half a quantum of where it is.
  EXPECT_NEAR(-5.0 + at<std::int16_t>(d, a0 + 4) * 0.01, -12.345, 0.005 + 1e-6);
  EXPECT_NEAR(at<std::int16_t>(d, a0 + 6) * 0.01, 3.21, 0.005 + 1e-6);
  EXPECT_EQ(at<std::uint8_t>(d, a0 + 8), 0);
  EXPECT_EQ(at<std::uint8_t>(d, a0 + 9), 2);
  EXPECT_EQ(at<std::uint8_t>(d, a0 + 11), 0) << "walking towards +x";
  EXPECT_EQ(at<std::uint8_t>(d, a1 + 9), 3);
  EXPECT_EQ(at<std::uint8_t>(d, a1 + 10), 1);
  EXPECT_EQ(at<std::uint8_t>(d, a1 + 11), 192) << "walking towards -y: three quarters of a turn";
}

TEST(BrowserFrame, PositionsBeyondTheQuantisedRangeAreClampedNotWrapped) {
  client::WholeFrame f;
  f.agents = {agent(1, 1000.0f, -1000.0f, 0, 0, 2, 0)};
  const std::string d = encode_frame(f, Quantiser{0, 0, 0.01f}, {});
  EXPECT_EQ(at<std::int16_t>(d, kFrameHeaderBytes + 4), 32767);
  EXPECT_EQ(at<std::int16_t>(d, kFrameHeaderBytes + 6), -32767);
  EXPECT_EQ(at<std::uint8_t>(d, kFrameHeaderBytes + 8), 255) << "an unknown deck";
}

TEST(Glb, IsGltfThatAssimpReadsBackWithItsTrianglesAndColours) {
  std::vector<render::Vertex> v;
  for (int t = 0; t < 4; ++t)
    for (int k = 0; k < 3; ++k)
      v.push_back({{static_cast<float>(t + (k == 1)), static_cast<float>(k == 2), 12.5f}, {0, 0, 1}, {0.86f, 0.84f, 0.78f}});
  const std::string glb = write_glb(v);
  ASSERT_EQ(glb.substr(0, 4), "glTF");
  EXPECT_EQ(at<std::uint32_t>(glb, 8), glb.size());
  EXPECT_EQ(glb.size() % 4, 0u);
  const auto file = velos::test::temp_file("glb", "decks", glb, ".glb");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(file.string(), 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumMeshes, 1u);
  const aiMesh* m = scene->mMeshes[0];
  EXPECT_EQ(m->mNumVertices, 12u);
  EXPECT_EQ(m->mNumFaces, 4u);
  ASSERT_TRUE(m->HasVertexColors(0));
  EXPECT_NEAR(m->mColors[0][0].r, 0.86f, 1e-6);
  EXPECT_NEAR(m->mVertices[0].z, 12.5f, 1e-6) << "the ship frame as it is (z up)";
}
