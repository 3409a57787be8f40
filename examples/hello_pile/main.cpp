// hello_pile: an application's b2World with a granular pile in it and one of
// the application's own bodies (a box, solved by Box2D) dropped on the pile.
// Headless; prints the pile's state and exits non-zero if something is off.
// The pile runs in a game loop: frames of 1/60 time unit, each pile.advance(),
// which takes the whole sub-steps of dt (1e-4) that the frame covers.
#include <box2d/box2d.h>

#include <cstdio>

#include <arches/arch_finder.h>
#include <arches/box2d/granular_pile.h>
#include <arches/packing_fraction.h>
#include <arches/supports.h>

int main() {
    b2World world(b2Vec2(0.0f, -1.0f));  // reduced units: d = m = g = 1
    arches::box2d::GranularPile pile(&world, arches::box2d::GranularDef{});
    arches::ContactChronology chronology;
    pile.set_contact_observer(&chronology);
    pile.add_box({});  // the paper's box, L = 12.39 d

    // 60 grains on a loose lattice above the floor, with a little sideways spin.
    for (int k = 0; k < 60; ++k)
        pile.add_grain({0.8 + 1.05 * (k % 10) + 0.1 * (k / 10 % 2), 0.7 + 1.2 * (k / 10), 0.0, 0.0, 0.1 * (k % 3 - 1)});
    const double frame = 1.0 / 60.0;                 // [sqrt(d/g)]
    for (int f = 0; f < 600; ++f) pile.advance(frame);  // 10 time units: the grains fall and settle

    // The application's own body: a 2 d x 1 d box dropped from above.
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(6.0f, 12.0f);
    b2Body* box = world.CreateBody(&bd);
    b2PolygonShape shape;
    shape.SetAsBox(1.0f, 0.5f);
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.density = 1.0f;
    fd.friction = 0.5f;
    box->CreateFixture(&fd);
    for (int f = 0; f < 600; ++f) pile.advance(frame);  // 10 more: the box lands and settles

    const arches::Configuration c = pile.configuration();
    const arches::Supports supports = arches::find_supports(c);
    const arches::ArchStructure arches = arches::find_arches(c, supports);
    std::printf("hello_pile: %d grains, %zu contacts, phi = %.3f, %zu arches, %lld contact births\n",
                pile.grain_count(), c.contacts.size(), arches::measure_packing_fraction(c).phi,
                arches.arches.size(), static_cast<long long>(chronology.births()));
    std::printf("hello_pile: box at z = %.3f d, speed %.1e sqrt(gd)\n", box->GetPosition().y,
                box->GetLinearVelocity().Length());
    const bool ok = pile.step_count() == 200000 && c.contacts.size() > 60 && box->GetPosition().y > 3.0 && box->GetLinearVelocity().Length() < 0.05;
    return ok ? 0 : 1;
}
