// coreScene: the trajectory model's physics core alone (hardSphere's
// StepResolver, no OpenFOAM) on a scene of spheres in a walled box
// [lower, upper], at a fixed time step, optionally under uniform gravity.
// It does per step what the plugin does (TrajectoryCollision::nSubCycles
// and the two half-steps), without OpenFOAM's mesh, tracking and I/O:
//
//   w = U + a dt/2                 (the paths are predicted with the mean
//                                   velocity of the step, as in the plugin)
//   resolve the step's collisions along straight paths (StepResolver)
//   x += D,  U = w_fin + a dt/2
//
// Free flight under gravity is therefore exact (x + U dt + a dt^2/2), where
// OpenFOAM's tracker integrates it to first order. Settings are the
// plugin's defaults: contactDuration 1e-7 s (TC rule), maxEventsPerParcel
// 1000, restingSpeed 2 |a| dt, restingOverlap 5e-7, rotation on, ordered.
//
// Usage:
//   coreScene -scene scene.dat -box Lx Ly Lz -e E -mu MU -dt DT
//       [-wallE E] [-wallMu MU] [-g gx gy gz] [-lower x y z] [-ordered 0|1]
//       (-times t1 t2 ... | -every DT -end T) [-out states.dat]
//       [-counts counts.dat]
//
// scene.dat, states.dat and counts.dat as hardSphereReference's (the scene
// format of sceneFile.hpp; states: time origProc origId x y z Ux Uy Uz
// omegax omegay omegaz d rho). Output times must be multiples of DT (to
// 1e-6 of a step). The last line of stdout gives the process CPU time
// ("cpu ... s") and the particle-steps, for cost per particle-step.
#include "referenceSolver.hpp"
#include "sceneFile.hpp"
#include "stepResolver.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

using namespace hardSphere;

namespace {

[[noreturn]] void usage(const std::string& why)
{
    std::cerr << "coreScene: " << why << "\n"
        "usage: coreScene -scene FILE -box Lx Ly Lz -e E -mu MU -dt DT\n"
        "    [-wallE E] [-wallMu MU] [-g gx gy gz] [-lower x y z] [-ordered 0|1]\n"
        "    (-times t1 t2 ... | -every DT -end T) [-out FILE] [-counts FILE]\n";
    std::exit(2);
}

double number(const std::string& s)
{
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v))
    {
        usage("not a number: '" + s + "'");
    }
    return v;
}

double processCpuTime()
{
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9*ts.tv_nsec;
}

} // namespace

int main(int argc, char** argv)
{
    std::vector<std::string> a(argv + 1, argv + argc);
    std::string sceneFile, outFile, countsFile;
    Vector lower = Vector::Zero(), upper = Vector::Zero(), g = Vector::Zero();
    ContactLaw pairLaw, wallLaw;
    std::vector<double> times;
    double dt = 0, every = 0, endTime = -1;
    bool ordered = true, haveBox = false, haveE = false, haveMu = false;
    bool haveWallE = false, haveWallMu = false;

    auto need = [&](std::size_t i, std::size_t n)
    {
        if (i + n >= a.size()) usage("option " + a[i] + " needs " + std::to_string(n) + " value(s)");
    };
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        const std::string& o = a[i];
        if (o == "-scene") { need(i, 1); sceneFile = a[++i]; }
        else if (o == "-out") { need(i, 1); outFile = a[++i]; }
        else if (o == "-counts") { need(i, 1); countsFile = a[++i]; }
        else if (o == "-box") { need(i, 3); for (int k = 0; k < 3; ++k) upper[k] = number(a[++i]); haveBox = true; }
        else if (o == "-lower") { need(i, 3); for (int k = 0; k < 3; ++k) lower[k] = number(a[++i]); }
        else if (o == "-g") { need(i, 3); for (int k = 0; k < 3; ++k) g[k] = number(a[++i]); }
        else if (o == "-e") { need(i, 1); pairLaw.restitution = number(a[++i]); haveE = true; }
        else if (o == "-mu") { need(i, 1); pairLaw.friction = number(a[++i]); haveMu = true; }
        else if (o == "-wallE") { need(i, 1); wallLaw.restitution = number(a[++i]); haveWallE = true; }
        else if (o == "-wallMu") { need(i, 1); wallLaw.friction = number(a[++i]); haveWallMu = true; }
        else if (o == "-dt") { need(i, 1); dt = number(a[++i]); }
        else if (o == "-ordered") { need(i, 1); ordered = number(a[++i]) != 0; }
        else if (o == "-every") { need(i, 1); every = number(a[++i]); }
        else if (o == "-end") { need(i, 1); endTime = number(a[++i]); }
        else if (o == "-times")
        {
            while (i + 1 < a.size() && a[i + 1].rfind("-", 0) != 0) times.push_back(number(a[++i]));
        }
        else usage("unknown option " + o);
    }
    if (sceneFile.empty()) usage("-scene is required");
    if (!haveBox) usage("-box is required");
    if (!haveE || !haveMu) usage("-e and -mu are required");
    if (!(dt > 0)) usage("-dt is required and must be > 0");
    if (!haveWallE) wallLaw.restitution = pairLaw.restitution;
    if (!haveWallMu) wallLaw.friction = pairLaw.friction;
    if (every > 0 && endTime > 0)
    {
        const long n = std::lround(endTime/every);
        for (long k = 0; k <= n; ++k) times.push_back(k*every);
    }
    if (times.empty()) usage("no output times (-times or -every/-end)");
    std::vector<long> outputSteps;
    for (std::size_t k = 0; k < times.size(); ++k)
    {
        if (k > 0 && !(times[k] > times[k - 1])) usage("output times must increase");
        const long s = std::lround(times[k]/dt);
        if (std::abs(s*dt - times[k]) > 1e-6*dt || s < 0)
        {
            usage("output time " + std::to_string(times[k]) + " is not a multiple of -dt");
        }
        outputSteps.push_back(s);
    }

    try
    {
        checkLaw(pairLaw);
        checkLaw(wallLaw);
        std::vector<Body> bodies;
        for (const SceneSphere& s : readScene(sceneFile))
        {
            Body b;
            b.position = s.position;
            b.velocity = s.velocity;
            b.angularVelocity = s.angularVelocity;
            b.radius = 0.5*s.diameter;
            b.mass = s.density*M_PI/6*s.diameter*s.diameter*s.diameter;
            b.id = long(bodies.size());
            for (int c = 0; c < 3; ++c)
            {
                if (b.position[c] - b.radius < lower[c] - 1e-12*b.radius
                 || b.position[c] + b.radius > upper[c] + 1e-12*b.radius)
                {
                    usage(sceneFile + ":" + std::to_string(s.line) + ": sphere not inside the box");
                }
            }
            bodies.push_back(b);
        }

        StepResolver resolver;
        resolver.setWalls(boxWalls(lower, upper));
        StepSettings settings;
        settings.pairLaw = pairLaw;
        settings.wallLaws = {wallLaw};
        settings.ordered = ordered;
        settings.contactDuration = 1e-7;
        const Vector halfKick = 0.5*dt*g;
        settings.restingSpeed = 4*halfKick.norm();

        std::FILE* out = outFile.empty() ? nullptr : std::fopen(outFile.c_str(), "w");
        std::FILE* counts = countsFile.empty() ? nullptr : std::fopen(countsFile.c_str(), "w");
        if ((!outFile.empty() && !out) || (!countsFile.empty() && !counts))
        {
            usage("cannot write the output files");
        }
        if (out)
        {
            std::fprintf(out, "# coreScene: %zu spheres, dt %.17g\n"
                "# time origProc origId x y z Ux Uy Uz omegax omegay omegaz d rho\n",
                bodies.size(), dt);
        }
        if (counts) std::fprintf(counts, "# time pairCollisions wallCollisions\n");

        StepStatistics total;
        std::vector<BodyOutcome> outcomes;
        long step = 0;
        for (std::size_t k = 0; k < times.size(); ++k)
        {
            for (; step < outputSteps[k]; ++step)
            {
                for (Body& b : bodies) b.velocity += halfKick;
                total += resolver.resolve(bodies, dt, settings, outcomes);
                for (std::size_t i = 0; i < bodies.size(); ++i)
                {
                    bodies[i].position += outcomes[i].displacement;
                    bodies[i].velocity = outcomes[i].velocity + halfKick;
                    bodies[i].angularVelocity = outcomes[i].angularVelocity;
                }
            }
            if (out)
            {
                for (std::size_t i = 0; i < bodies.size(); ++i)
                {
                    const Body& b = bodies[i];
                    const double d = 2*b.radius;
                    const double rho = b.mass/(M_PI/6*d*d*d);
                    const Vector& x = b.position;
                    const Vector& u = b.velocity;
                    const Vector& w = b.angularVelocity;
                    std::fprintf(out, "%.17g 0 %zu %.17g %.17g %.17g %.17g %.17g %.17g"
                        " %.17g %.17g %.17g %.17g %.17g\n", times[k], i, x[0], x[1], x[2],
                        u[0], u[1], u[2], w[0], w[1], w[2], d, rho);
                }
            }
            if (counts)
            {
                std::fprintf(counts, "%.17g %ld %ld\n", times[k], total.pairCollisions,
                             total.wallCollisions);
            }
        }
        if (out) std::fclose(out);
        if (counts) std::fclose(counts);
        std::printf("coreScene: %zu spheres, %ld steps of %g s, pair collisions %ld,"
            " wall collisions %ld, capped %ld, elastic by TC %ld, resting contacts %ld\n",
            bodies.size(), step, dt, total.pairCollisions, total.wallCollisions,
            total.cappedEvents, total.elasticByTC, total.restingContacts);
        std::printf("cpu %.6f s, particle-steps %ld\n", processCpuTime(),
                    long(bodies.size())*step);
    }
    catch (const InputError& err)
    {
        std::cerr << "coreScene: " << err.what() << "\n";
        return 1;
    }
    return 0;
}
