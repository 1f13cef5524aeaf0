//! \file main.cpp
//! An embedding code: builds a case as a Teuchos::ParameterList, runs it with trimps::Simulation
//! on the world communicator, and exits non-zero unless the run completed its three steps.
#include <Kokkos_Core.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <mpi.h>

#include <iostream>

#include "trimps/driver/Simulation.hpp"

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int code = 1;
  {
    Kokkos::ScopeGuard kokkos;
    Teuchos::ParameterList c("trimps");
    c.sublist("particles").set("spacing", 0.02);
    c.sublist("time").set("end", 0.003).set("dt", 1.0e-3);
    c.sublist("geometry").sublist("tank").set("x max", 0.2).set("height", 0.3);
    auto& water = c.sublist("geometry").sublist("fluid").sublist("water");
    water.set("x min", 0.0).set("x max", 0.2).set("y min", 0.0).set("y max", 0.1);
    trimps::SimulationOptions options;
    options.quiet = true;
    options.outputDirectory = argc > 1 ? argv[1] : "consumer_output";
    trimps::Simulation<2> simulation(c, Teuchos::DefaultComm<int>::getComm(), options);
    const auto status = simulation.run();
    std::cout << "embedded run: " << simulation.statistics().steps << " steps, status " << static_cast<int>(status)
              << std::endl;
    code = status == trimps::RunStatus::Completed && simulation.statistics().steps == 3 ? 0 : 1;
  }
  MPI_Finalize();
  return code;
}
