// Cost of the physics core alone: one step of a dilute gas (2% solid
// fraction, d = 1 mm, ~1 m/s, dt = 1e-4 s) in a walled box, for 1e3..1e5
// spheres, with the model's switches, and at ten times the step (about
// one diameter per step). Prints microseconds per body-step.
// Not a test: a benchmark whose figures go to doc/speed/core.md (docTable.py).
#include "stepResolver.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <random>

using namespace hardSphere;

namespace {

std::vector<Body> gas(int n, double& L)
{
    const double d = 1e-3, fraction = 0.02;
    L = std::cbrt(n*M_PI/6*d*d*d/fraction);
    const int m = int(std::ceil(std::cbrt(double(n))));
    const double h = L/m;
    std::mt19937_64 gen(42);
    std::uniform_real_distribution<double> jitter(-0.25, 0.25);
    std::normal_distribution<double> speed(0, 0.6);
    std::vector<Body> bodies;
    for (int i = 0; i < m && int(bodies.size()) < n; ++i)
        for (int j = 0; j < m && int(bodies.size()) < n; ++j)
            for (int k = 0; k < m && int(bodies.size()) < n; ++k)
            {
                Body b;
                b.position = Vector((i + 0.5 + jitter(gen))*h, (j + 0.5 + jitter(gen))*h,
                                    (k + 0.5 + jitter(gen))*h);
                b.velocity = Vector(speed(gen), speed(gen), speed(gen));
                b.angularVelocity = Vector(speed(gen), speed(gen), speed(gen))*1e3;
                b.radius = d/2;
                b.mass = 2500*M_PI/6*d*d*d;
                bodies.push_back(b);
            }
    return bodies;
}

} // namespace

int main()
{
    std::printf("| bodies | variant | us per body-step | pair/step | wall/step |\n");
    std::printf("|---|---|---|---|---|\n");
    for (const int n : {1000, 10000, 100000})
    {
        double L;
        std::vector<Body> bodies = gas(n, L);
        // Identities in a random order over the bodies in lattice order (a
        // cloud's parcels by cell, their identities anywhere: the core
        // orders by identity where order matters), and the bodies
        // themselves in a random order (near bodies far apart in memory)
        std::vector<Body> identified = bodies;
        {
            std::vector<std::int64_t> ids(n);
            for (int i = 0; i < n; ++i) ids[i] = i;
            std::shuffle(ids.begin(), ids.end(), std::mt19937_64(3));
            for (int i = 0; i < n; ++i) identified[i].id = {0, ids[i]};
        }
        std::vector<Body> shuffled = bodies;
        std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937_64(7));
        struct Variant { const char* name; bool rotation, ordered, walls; int layout; double dt; };
        for (const Variant v : {Variant{"ordered, rotation, walls", true, true, true, 0, 1e-4},
                                Variant{"rotation false", false, true, true, 0, 1e-4},
                                Variant{"ordered false", true, false, true, 0, 1e-4},
                                Variant{"no walls", true, true, false, 0, 1e-4},
                                Variant{"identities in random order", true, true, true, 1, 1e-4},
                                Variant{"bodies in random order", true, true, true, 2, 1e-4},
                                Variant{"step of one diameter (dt 1e-3)", true, true, true, 0, 1e-3}})
        {
            StepResolver resolver;
            if (v.walls)
            {
                resolver.setWalls(boxWalls(Vector::Zero(), Vector::Constant(L)));
            }
            StepSettings s;
            s.pairLaw = {0.9, 0.3};
            s.wallLaws = {{0.8, 0.2}};
            s.rotation = v.rotation;
            s.ordered = v.ordered;
            std::vector<BodyOutcome> out;
            std::vector<Body> state = v.layout == 2 ? shuffled : v.layout == 1 ? identified : bodies;
            const int steps = 50;
            StepStatistics total;
            double us = 0;
            for (int k = 0; k < steps; ++k)
            {
                const auto t0 = std::chrono::steady_clock::now();
                total += resolver.resolve(state, v.dt, s, out);
                us += std::chrono::duration<double, std::micro>(
                    std::chrono::steady_clock::now() - t0).count();
                for (int i = 0; i < n; ++i)
                {
                    state[i].position += out[i].displacement;
                    state[i].velocity = out[i].velocity;
                    state[i].angularVelocity = out[i].angularVelocity;
                }
            }
            std::printf("| %d | %s | %.3f | %.1f | %.1f |\n", n, v.name,
                        us/(double(n)*steps), double(total.pairCollisions)/steps,
                        double(total.wallCollisions)/steps);
        }
    }
    return 0;
}
