// The `ocplab` program: the command line over the validation problems and the four papers'
// problems and reproductions, registered through the same public path as anyone's.
#include "ocplab/app/cli.h"
#include "ocplab/papers/paper_problems.h"
#include "ocplab/papers/paper_registry.h"

int main(int argc, char** argv) {
  ocplab::CliCatalogue catalogue = ocplab::DefaultCatalogue(ocplab::papers::PaperProblems());
  catalogue.papers = ocplab::papers::Papers();
  return ocplab::RunCli(argc, argv, catalogue);
}
