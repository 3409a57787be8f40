// A witness of who steps a b2World: a kinematic body without fixtures that only
// its owner's b2World::Step calls move, back and forth between x = 0 and
// x = float(T) (T: the step). Any other Step moves it somewhere else, even when no
// contact would notice (grains in flight). It costs one one-body island per step
// and shows in GetBodyList() and GetBodyCount(); it touches nothing, so the
// other bodies' bits are the same with or without it (docs/embedding.md, "Misuse").
#pragma once

class b2Body;
class b2World;

namespace arches::box2d::detail {

class WorldStepSentinel {
public:
    explicit WorldStepSentinel(b2World* world);
    /// Destroys the body, unless the world is locked (destroyed from inside a callback).
    ~WorldStepSentinel();
    WorldStepSentinel(const WorldStepSentinel&) = delete;
    WorldStepSentinel& operator=(const WorldStepSentinel&) = delete;

    /// Before the owner's Step: a velocity that takes the body to the other end.
    void before_step();
    /// After the owner's Step: where it left the body.
    void after_step();
    /// Whether the body is not where the owner's last Step left it.
    bool moved() const;
    /// Takes the body's position as the owner's (so a misuse is reported once).
    void acknowledge() { after_step(); }

private:
    b2World* world_;
    b2Body* body_;
    float x_ = 0.0f;  // where the owner's last step left it
};

}  // namespace arches::box2d::detail
