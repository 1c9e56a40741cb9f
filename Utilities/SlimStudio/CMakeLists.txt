# slim-studio: the ParaView-style desktop application (issue #13); everything but main()
# is in SLIM::Qt (Module/Qt).
add_executable(slim-studio main.cxx)
target_link_libraries(slim-studio PRIVATE SLIM::Qt VTK::GUISupportQt VTK::RenderingOpenGL2)
install(TARGETS slim-studio RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
