# A user's own robot, built against an installed Tino and nothing else:
#   cmake -S examples/lab -B build-lab -DCMAKE_PREFIX_PATH=<Tino's prefix>
#   cmake --build build-lab
#   tino-sim --map examples/lab/lab.map --door LabFront=closed &
#   build-lab/lab-robot -a COND_PLAN_FOR_Docked
# Its own building (lab.map), its own KB (lab.kb) and its own behavior (Dock,
# dock.cpp), used by the KB's binding `DockAtBench = Dock(Lab)`.
cmake_minimum_required(VERSION 3.25)
project(tino_lab LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Tino 0.1 REQUIRED)

# The lab's behaviors, and the manifest of them tinoc checks bindings against.
add_library(lab_behaviors STATIC dock.cpp)
target_link_libraries(lab_behaviors PUBLIC Tino::behaviors)
tino_add_vocabulary(lab_behaviors NAME lab)

# The plan for Docked, compiled from the KB whenever it changes.
tino_add_activities(lab_activities KB lab.kb WEAK VOCABULARY lab_behaviors)

tino_add_robot(lab-robot ACTIVITIES lab_activities LIBRARIES lab_behaviors DEFAULT_MAP ${CMAKE_CURRENT_SOURCE_DIR}/lab.map)
