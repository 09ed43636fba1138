// boxScene: the command line and the output of the programs that run a
// scene of spheres in a walled box (hardSphereReference, coreScene): the
// options they share, the check that the spheres are inside the box, and
// the states and counts files (as trajectoryParcels -dump writes them).
#pragma once

#include "closure.hpp"
#include "sceneFile.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace boxScene {

using hardSphere::ContactLaw;
using hardSphere::Vector;

//- Options every box-scene program takes.
struct Options
{
    std::string scene, out, counts;
    Vector lower = Vector::Zero();
    Vector upper = Vector::Zero();
    Vector gravity = Vector::Zero();
    ContactLaw pairLaw, wallLaw;
    std::vector<double> times;      //!< output times, increasing
};

//- The command line, read one option at a time.
class CommandLine
{
    std::vector<std::string> args_;
    std::string program_, usage_;

public:
    CommandLine(int argc, char** argv, std::string program, std::string usage)
    :
        args_(argv + 1, argv + argc),
        program_(std::move(program)),
        usage_(std::move(usage))
    {}

    [[noreturn]] void fail(const std::string& why) const
    {
        std::cerr << program_ << ": " << why << "\nusage: " << usage_ << "\n";
        std::exit(2);
    }

    double number(const std::string& s) const
    {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0' || !std::isfinite(v))
        {
            fail("not a number: '" + s + "'");
        }
        return v;
    }

    //- Read the options; extra(option, next) handles a program's own
    //  (next() returns its following value) and returns false if unknown.
    Options parse
    (
        const std::function<bool(const std::string&, const std::function<double()>&)>& extra
    ) const
    {
        Options o;
        double every = 0, endTime = -1;
        bool haveBox = false, haveE = false, haveMu = false;
        bool haveWallE = false, haveWallMu = false;
        std::size_t i = 0;
        auto value = [&]() -> const std::string&
        {
            if (i + 1 >= args_.size()) fail("option " + args_[i] + " needs a value");
            return args_[++i];
        };
        auto next = [&]() { return number(value()); };
        auto vector = [&](Vector& v) { for (int k = 0; k < 3; ++k) v[k] = next(); };
        for (; i < args_.size(); ++i)
        {
            const std::string& a = args_[i];
            if (a == "-scene") o.scene = value();
            else if (a == "-out") o.out = value();
            else if (a == "-counts") o.counts = value();
            else if (a == "-box") { vector(o.upper); haveBox = true; }
            else if (a == "-lower") vector(o.lower);
            else if (a == "-g") vector(o.gravity);
            else if (a == "-e") { o.pairLaw.restitution = next(); haveE = true; }
            else if (a == "-mu") { o.pairLaw.friction = next(); haveMu = true; }
            else if (a == "-wallE") { o.wallLaw.restitution = next(); haveWallE = true; }
            else if (a == "-wallMu") { o.wallLaw.friction = next(); haveWallMu = true; }
            else if (a == "-every") every = next();
            else if (a == "-end") endTime = next();
            else if (a == "-times")
            {
                while (i + 1 < args_.size() && args_[i + 1].rfind("-", 0) != 0)
                {
                    o.times.push_back(number(args_[++i]));
                }
            }
            else if (!extra(a, next)) fail("unknown option " + a);
        }
        if (o.scene.empty()) fail("-scene is required");
        if (!haveBox) fail("-box is required");
        if (!haveE || !haveMu) fail("-e and -mu are required");
        if (!haveWallE) o.wallLaw.restitution = o.pairLaw.restitution;
        if (!haveWallMu) o.wallLaw.friction = o.pairLaw.friction;
        return withEvery(o, every, endTime);
    }

    //- -every DT -end T adds the times DT, 2 DT, .. T (and 0 when from0)
    Options withEvery(Options o, double every, double endTime) const
    {
        if (every > 0 && endTime > 0)
        {
            const long n = std::lround(endTime/every);
            for (long k = fromZero ? 0 : 1; k <= n; ++k) o.times.push_back(k*every);
        }
        if (o.times.empty()) fail("no output times (-times or -every/-end)");
        for (std::size_t k = 1; k < o.times.size(); ++k)
        {
            if (!(o.times[k] > o.times[k - 1])) fail("output times must increase");
        }
        return o;
    }

    //- Whether -every/-end starts at time 0
    bool fromZero = false;

    //- The spheres of the scene file, each checked to be inside the box
    std::vector<hardSphere::SceneSphere> spheres(const Options& o) const
    {
        std::vector<hardSphere::SceneSphere> all = hardSphere::readScene(o.scene);
        for (const hardSphere::SceneSphere& s : all)
        {
            const double r = 0.5*s.diameter;
            for (int c = 0; c < 3; ++c)
            {
                if (s.position[c] - r < o.lower[c] - 1e-12*r
                 || s.position[c] + r > o.upper[c] + 1e-12*r)
                {
                    fail(o.scene + ":" + std::to_string(s.line) + ": sphere not inside the box");
                }
            }
        }
        return all;
    }
};

//- Mass of a sphere of diameter d and density rho
inline double massOf(double d, double rho)
{
    return rho*M_PI/6*d*d*d;
}

//- The states and counts files
class Output
{
    std::FILE* states_ = nullptr;
    std::FILE* counts_ = nullptr;

public:
    Output(const Options& o, const CommandLine& cl, const std::string& title)
    {
        states_ = o.out.empty() ? nullptr : std::fopen(o.out.c_str(), "w");
        counts_ = o.counts.empty() ? nullptr : std::fopen(o.counts.c_str(), "w");
        if ((!o.out.empty() && !states_) || (!o.counts.empty() && !counts_))
        {
            cl.fail("cannot write the output files");
        }
        if (states_)
        {
            std::fprintf(states_, "# %s\n"
                "# time origProc origId x y z Ux Uy Uz omegax omegay omegaz d rho\n",
                title.c_str());
        }
        if (counts_) std::fprintf(counts_, "# time pairCollisions wallCollisions\n");
    }

    ~Output()
    {
        if (states_) std::fclose(states_);
        if (counts_) std::fclose(counts_);
    }

    Output(const Output&) = delete;
    Output& operator=(const Output&) = delete;

    //- One sphere's state at time t
    void state
    (
        double t, std::size_t id, const Vector& x, const Vector& u, const Vector& w,
        double radius, double mass
    )
    {
        if (!states_) return;
        const double d = 2*radius;
        const double rho = mass/(M_PI/6*d*d*d);
        std::fprintf(states_, "%.17g 0 %zu %.17g %.17g %.17g %.17g %.17g %.17g"
            " %.17g %.17g %.17g %.17g %.17g\n", t, id, x[0], x[1], x[2],
            u[0], u[1], u[2], w[0], w[1], w[2], d, rho);
    }

    //- The collisions counted up to time t
    void counts(double t, long pair, long wall)
    {
        if (counts_) std::fprintf(counts_, "%.17g %ld %ld\n", t, pair, wall);
    }
};

} // namespace boxScene
