# SPDX-License-Identifier: Apache-2.0
# The systemd units of a robot deployment (README, "Running on a robot with systemd"). The unit
# templates name the binaries by the install prefix, and `cmake --install --prefix P` may give
# another prefix than the one configured, so the units are rendered at install time, from the
# prefix the files are installed under: what `cmake --install` writes is what the tests verify
# (tests/integration/systemd). Units and the sysusers.d file go where systemd looks for them:
# PREFIX/lib/systemd/system, PREFIX/lib/sysusers.d and PREFIX/lib/tmpfiles.d for the prefixes /usr
# and /usr/local, else /etc/systemd/system, /etc/sysusers.d and /etc/tmpfiles.d
# (STREAK_SYSTEMD_UNITDIR and STREAK_SYSUSERSDIR override; tmpfiles.d goes beside sysusers.d).
# The environment file's template goes to PREFIX/share/streak/streak.env: install.sh copies it to
# /etc/streak/streak.env only when that does not exist yet, never over an edited one.
include(GNUInstallDirs)

set(STREAK_SYSTEMD_CONFDIR "/etc/streak" CACHE PATH
    "Folder of streak.env and the security folder the units read")
set(STREAK_SYSTEMD_UNITDIR "" CACHE PATH
    "Where the units are installed (empty: from the install prefix, see deploy/systemd)")
set(STREAK_SYSUSERSDIR "" CACHE PATH
    "Where the sysusers.d file is installed (empty: from the install prefix)")

set(streak_systemd_units streak-ingest streak-graph streak-buffer streak-train streak-predict)
set(streak_systemd_sources)
foreach(unit ${streak_systemd_units})
  list(APPEND streak_systemd_sources ${CMAKE_CURRENT_SOURCE_DIR}/${unit}.service.in)
endforeach()
list(APPEND streak_systemd_sources ${CMAKE_CURRENT_SOURCE_DIR}/streak.target)

# Runs inside cmake_install.cmake, where CMAKE_INSTALL_PREFIX is the prefix in effect (--prefix);
# file(INSTALL) adds DESTDIR itself.
install(CODE "
  set(STREAK_BINDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  set(STREAK_DOCDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DOCDIR}\")
  set(STREAK_CONFDIR \"${STREAK_SYSTEMD_CONFDIR}\")
  set(unitdir \"${STREAK_SYSTEMD_UNITDIR}\")
  set(sysusersdir \"${STREAK_SYSUSERSDIR}\")
  if(CMAKE_INSTALL_PREFIX MATCHES \"^/usr(/local)?/?$\")
    string(REGEX REPLACE \"/$\" \"\" prefix \"\${CMAKE_INSTALL_PREFIX}\")
    if(NOT unitdir)
      set(unitdir \"\${prefix}/lib/systemd/system\")
    endif()
    if(NOT sysusersdir)
      set(sysusersdir \"\${prefix}/lib/sysusers.d\")
    endif()
  else()
    if(NOT unitdir)
      set(unitdir \"/etc/systemd/system\")
    endif()
    if(NOT sysusersdir)
      set(sysusersdir \"/etc/sysusers.d\")
    endif()
  endif()
  set(rendered \"${CMAKE_CURRENT_BINARY_DIR}/rendered\")
  file(REMOVE_RECURSE \"\${rendered}\")
  foreach(source ${streak_systemd_sources})
    get_filename_component(name \"\${source}\" NAME)
    string(REGEX REPLACE \"[.]in$\" \"\" name \"\${name}\")
    configure_file(\"\${source}\" \"\${rendered}/\${name}\" @ONLY)
  endforeach()
  file(GLOB units \"\${rendered}/*\")
  file(INSTALL \${units} DESTINATION \"\${unitdir}\" FILE_PERMISSIONS OWNER_READ OWNER_WRITE
       GROUP_READ WORLD_READ)
  file(INSTALL \"${CMAKE_CURRENT_SOURCE_DIR}/streak.sysusers\" DESTINATION \"\${sysusersdir}\"
       RENAME streak.conf FILE_PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
  string(REPLACE sysusers.d tmpfiles.d tmpfilesdir \"\${sysusersdir}\")
  file(INSTALL \"${CMAKE_CURRENT_SOURCE_DIR}/streak.tmpfiles\" DESTINATION \"\${tmpfilesdir}\"
       RENAME streak.conf FILE_PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
" COMPONENT systemd)
install(FILES streak.env DESTINATION ${CMAKE_INSTALL_DATADIR}/streak COMPONENT systemd)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/deploy/security/make-certs.sh
        DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME streak-make-certs COMPONENT systemd)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT systemd)
