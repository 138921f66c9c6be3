#define CLI_GREY 0.25
