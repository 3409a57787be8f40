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

// A pulse's trigonometry survives the codec: a pile saved in the middle of a portable
// tap, encoded, decoded and restored, goes on with the original's bits, while the same
// state decoded as a libm pulse (the byte dropped) goes elsewhere. The default writes
// nothing: a libm state's bytes are those of the format before the choice existed, and
// a portable one's add the (empty) size vectors and one byte.
TEST(PileStateCodec, APortablePulseRoundTripsAndTheDefaultWritesNothing) {
    Pile pile(PileDef{});
    DepositionDef dep;
    dep.grain_count = 200;
    deposit_dilute(pile, dep);
    pile.step(30000);  // fallen onto the floor, so that the box's motion reaches the grains
    pile.set_box_pulse(BoxPulse::tap(8.0, pile.time(), M_PI / 2.0, 1.0, BoxTrigonometry::portable));
    pile.step(500);  // mid-pulse (it lasts 3183 steps)
    const PileState state = pile.save_state();
    ASSERT_EQ(state.pulse.trigonometry, BoxTrigonometry::portable);
    const std::string bytes = encoded(state);
    const PileState back = decoded(bytes);
    EXPECT_EQ(back.pulse.trigonometry, BoxTrigonometry::portable);
    PileState as_libm = state;
    as_libm.pulse.trigonometry = BoxTrigonometry::libm;
    EXPECT_EQ(bytes.size(), encoded(as_libm).size() + 2 * sizeof(uint64_t) + 1);
    Pile a(PileDef{}), b(PileDef{}), c(PileDef{});
    a.restore_state(state);
    b.restore_state(back);
    c.restore_state(decoded(encoded(as_libm)));
    for (Pile* p : {&a, &b, &c}) p->step(2000);
    EXPECT_EQ(a.state_hash(), b.state_hash());
    EXPECT_NE(a.state_hash(), c.state_hash());
    std::string bad = bytes;
    bad.back() = 7;
    detail::ByteReader r(bad.data(), bad.size(), "truncated");
    EXPECT_THROW(detail::get_pile_state(r), std::runtime_error);
}
