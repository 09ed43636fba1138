// coreScene: the trajectory model's physics core alone (hardSphere's
// StepResolver, no OpenFOAM) on a scene of spheres in a walled box
// [lower, upper], at a fixed time step, optionally under uniform gravity.
// It does per step what the plugin does (TrajectoryCollision::nSubCycles
// and the two half-steps), without OpenFOAM's mesh, tracking and I/O:
//
//   resolve the step's collisions along the ballistic paths under the
//   acceleration a (StepResolver), then x += D, U = u_fin
//
// as the plugin does, free flight under gravity is exact
// (x + U dt + a dt^2/2). Settings are the
// plugin's defaults: contactDuration 1e-7 s (TC rule), maxEventsPerParcel
// 1000, restingSpeed 2 |a| dt, networkImpacts on, restingOverlap 1e-3,
// rotation on, ordered.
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
#include "../boxScene.hpp"
#include "stepResolver.hpp"

#include <ctime>

using namespace hardSphere;

namespace {

double processCpuTime()
{
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9*ts.tv_nsec;
}

} // namespace

int main(int argc, char** argv)
{
    boxScene::CommandLine cl(argc, argv, "coreScene",
        "coreScene -scene FILE -box Lx Ly Lz -e E -mu MU -dt DT\n"
        "    [-wallE E] [-wallMu MU] [-g gx gy gz] [-lower x y z] [-ordered 0|1]\n"
        "    (-times t1 t2 ... | -every DT -end T) [-out FILE] [-counts FILE]");
    cl.fromZero = true;
    double dt = 0;
    bool ordered = true;
    const boxScene::Options o = cl.parse
    (
        [&](const std::string& a, const std::function<double()>& next)
        {
            if (a == "-dt") dt = next();
            else if (a == "-ordered") ordered = next() != 0;
            else return false;
            return true;
        }
    );
    if (!(dt > 0)) cl.fail("-dt is required and must be > 0");
    std::vector<long> outputSteps;
    for (const double t : o.times)
    {
        const long s = std::lround(t/dt);
        if (std::abs(s*dt - t) > 1e-6*dt || s < 0)
        {
            cl.fail("output time " + std::to_string(t) + " is not a multiple of -dt");
        }
        outputSteps.push_back(s);
    }

    try
    {
        checkLaw(o.pairLaw);
        checkLaw(o.wallLaw);
        std::vector<Body> bodies;
        for (const SceneSphere& s : cl.spheres(o))
        {
            Body b;
            b.position = s.position;
            b.velocity = s.velocity;
            b.angularVelocity = s.angularVelocity;
            b.radius = 0.5*s.diameter;
            b.mass = boxScene::massOf(s.diameter, s.density);
            b.id = {0, std::int64_t(bodies.size())};
            b.acceleration = o.gravity;
            bodies.push_back(b);
        }

        StepResolver resolver;
        resolver.setWalls(boxWalls(o.lower, o.upper));
        StepSettings settings;
        settings.pairLaw = o.pairLaw;
        settings.wallLaws = {o.wallLaw};
        settings.ordered = ordered;
        settings.contactDuration = 1e-7;
        settings.restingSpeed = 2*dt*o.gravity.norm();

        char title[128];
        std::snprintf(title, sizeof(title), "coreScene: %zu spheres, dt %.17g", bodies.size(), dt);
        boxScene::Output output(o, cl, title);
        StepStatistics total;
        std::vector<BodyOutcome> outcomes;
        long step = 0;
        for (std::size_t k = 0; k < o.times.size(); ++k)
        {
            for (; step < outputSteps[k]; ++step)
            {
                total += resolver.resolve(bodies, dt, settings, outcomes);
                for (std::size_t i = 0; i < bodies.size(); ++i)
                {
                    bodies[i].position += outcomes[i].displacement;
                    bodies[i].velocity = outcomes[i].velocity;
                    bodies[i].angularVelocity = outcomes[i].angularVelocity;
                }
            }
            for (std::size_t i = 0; i < bodies.size(); ++i)
            {
                const Body& b = bodies[i];
                output.state(o.times[k], i, b.position, b.velocity, b.angularVelocity,
                             b.radius, b.mass);
            }
            output.counts(o.times[k], total.pairCollisions, total.wallCollisions);
        }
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
