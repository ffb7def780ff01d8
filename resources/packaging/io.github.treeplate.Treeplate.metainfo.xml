<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata: what software centres show. CMake fills in the values between at signs (packaging/CMakeLists.txt);
     tests/test_install.sh checks the installed file with appstreamcli. -->
<component type="desktop-application">
  <id>io.github.treeplate.Treeplate</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>Treeplate</name>
  <summary>Design, run and debug behavior trees with memory and node templates</summary>
  <description>
    <p>
      Treeplate is a desktop editor and step-by-step debugger for behavior trees with memory and node
      templates, the model of E. Safronov's ABTM libraries. Files written for ABTM-1 and ABTM-2 load as
      they are.
    </p>
    <ul>
      <li>Draw the tree top-down, with templated nodes hidden or expanded into their members</li>
      <li>Step the tree tick by tick, step back, and watch every node's state and every variable</li>
      <li>Edit on the canvas or in the YAML text, kept in step, with undo for every change</li>
      <li>Write reusable node templates and make one from a selected subtree</li>
      <li>Run trees on a numeric memory or on ABTM-2's JavaScript memory</li>
    </ul>
    <p>
      The command-line tool treeplate-cli validates, expands, runs, formats and draws the same files.
    </p>
  </description>
  <launchable type="desktop-id">io.github.treeplate.Treeplate.desktop</launchable>
  <url type="homepage">@TREEPLATE_HOMEPAGE@</url>
  <url type="bugtracker">@TREEPLATE_HOMEPAGE@/issues</url>
  <developer_name>The Treeplate developers</developer_name>
  <screenshots>
    <screenshot type="default">
      <caption>The Latch example at tick 4: the latch holds S, its child is not ticked</caption>
      <image>@TREEPLATE_RAW_URL@/resources/screenshots/latch-tick4.png</image>
    </screenshot>
  </screenshots>
  <content_rating type="oars-1.1"/>
  <categories>
    <category>Development</category>
  </categories>
  <provides>
    <binary>treeplate</binary>
    <binary>treeplate-cli</binary>
    <mediatype>application/x-yaml</mediatype>
  </provides>
  <releases>
    <release version="@PROJECT_VERSION@" date="@TREEPLATE_RELEASE_DATE@"/>
  </releases>
</component>
