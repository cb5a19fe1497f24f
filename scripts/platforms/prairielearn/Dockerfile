# The grader's image for PrairieLearn's external grading (./sandbox autograder prairielearn DIR
# writes this beside tree/, the instructor's tree). Debian 12, the platform the project is
# built and tested on; students never see the image's files, only the results.
#   docker build --platform linux/amd64 -t YOU/gl-shading-grader .
FROM debian:12

COPY tree /opt/sandbox
# Every package the project lists (python3-glad generates the GL loader), then the grader
# alone, Release; the apt lists go to keep the image small.
RUN /opt/sandbox/scripts/install-deps \
 && cmake -S /opt/sandbox -B /opt/sandbox/build -DCMAKE_BUILD_TYPE=Release \
 && cmake --build /opt/sandbox/build -j2 --target grader \
 && rm -rf /var/lib/apt/lists/*

ENTRYPOINT ["/opt/sandbox/scripts/platforms/prairielearn/entrypoint.sh"]
