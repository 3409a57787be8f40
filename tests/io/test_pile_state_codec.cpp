// The byte encoding of a PileState (arches/pile_state_codec.h): a polydisperse
// pile's sizes survive it, and a monodisperse pile's bytes carry none.
#include <gtest/gtest.h>

#include "arches/byte_codec.h"
#include "arches/pile_state_codec.h"
#include "arches/scene.h"

using namespace arches;

namespace {

std::string encoded(const PileState& state) {
    detail::ByteWriter w;
    detail::put_pile_state(w, state);
    return w.bytes();
}

PileState decoded(const std::string& bytes) {
    detail::ByteReader r(bytes.data(), bytes.size(), "truncated");
    PileState state = detail::get_pile_state(r);
    EXPECT_TRUE(r.at_end());
    return state;
}

PileState settled_state(SizeDistributionKind kind) {
    Pile pile(PileDef{});
    DepositionDef dep;
    dep.grain_count = 200;
    dep.sizes.kind = kind;
    deposit_dilute(pile, dep);
    pile.step(4000);
    return pile.save_state();
}

}  // namespace

// Encoded, decoded and restored, a bidisperse pile continues with the bits of the
// original state; its sizes add exactly two vectors of N doubles (with their lengths).
TEST(PileStateCodec, PolydisperseSizesRoundTripExactly) {
    const PileState state = settled_state(SizeDistributionKind::Bidisperse);
    ASSERT_EQ(state.diameters.size(), 200u);
    const PileState back = decoded(encoded(state));
    EXPECT_EQ(back.diameters, state.diameters);
    EXPECT_EQ(back.masses, state.masses);
    Pile a(PileDef{}), b(PileDef{});
    a.restore_state(state);
    b.restore_state(back);
    a.step(2000);
    b.step(2000);
    EXPECT_EQ(a.state_hash(), b.state_hash());
    PileState unsized = state;
    unsized.diameters.clear();
    unsized.masses.clear();
    EXPECT_EQ(encoded(state).size(), encoded(unsized).size() + 2 * sizeof(uint64_t) + 2 * 200 * sizeof(double));
}

// A monodisperse pile's state ends at its storage order, as before sizes existed.
TEST(PileStateCodec, MonodisperseStateCarriesNoSizes) {
    const PileState state = settled_state(SizeDistributionKind::Monodisperse);
    EXPECT_TRUE(state.diameters.empty());
    const PileState back = decoded(encoded(state));
    EXPECT_TRUE(back.diameters.empty());
    EXPECT_TRUE(back.masses.empty());
}
