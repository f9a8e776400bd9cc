// The subcommands of the `cmotion` binary. Each RunX parses its flags and
// calls the library; it returns the exit status. Errors propagate as
// exceptions and are turned into one line by main().
#pragma once

namespace cmotion {

int RunSynth(int argc, char** argv);
int RunEval(int argc, char** argv);
int RunMeasure(int argc, char** argv);
int RunCorrespond(int argc, char** argv);
int RunBench(int argc, char** argv);
int RunManifold(int argc, char** argv);
int RunAnimate(int argc, char** argv);
int RunSilhouettes(int argc, char** argv);
int RunMeasureRepair(int argc, char** argv);
int RunMeasureSegmentation(int argc, char** argv);
int RunMeasurePhoto(int argc, char** argv);
int RunMeasureFill(int argc, char** argv);
int RunRepair(int argc, char** argv);

}  // namespace cmotion
