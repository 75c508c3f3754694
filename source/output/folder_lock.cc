// The lock that keeps two runs out of one results folder; see
// folder_lock.h.
#include <invertible_elasticity/output/folder_lock.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace InvertibleElasticity
{
  namespace Output
  {
    FolderLock::~FolderLock()
    {
      release();
    }



    std::string
    FolderLock::acquire(const std::string &folder)
    {
      release();
      const std::string file = folder + ".lock";
      // The file may be replaced between open and flock by a run that
      // releases its lock (and removes the file): the lock only counts if
      // the path still names the locked file afterwards.
      for (unsigned int attempt = 0; attempt < 10; ++attempt)
        {
          // Never through a symbolic link, and never a file of the user's:
          // a lock file is empty or holds the pid of the run that made it.
          const int fd = ::open(file.c_str(),
                                O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW,
                                0644);
          if (fd < 0 && errno == ELOOP)
            return "'" + file +
                   "' is a symbolic link, not a lock file of this program; "
                   "remove it or choose another Output folder.";
          if (fd < 0)
            return "cannot create the lock file '" + file +
                   "': " + std::strerror(errno) + ".";
          if (::flock(fd, LOCK_EX | LOCK_NB) != 0)
            {
              const int  error     = errno;
              char       owner[32] = {0};
              const auto n         = ::pread(fd, owner, sizeof(owner) - 1, 0);
              ::close(fd);
              if (error == EWOULDBLOCK)
                {
                  std::string pid(owner, n > 0 ? n : 0);
                  while (!pid.empty() &&
                         (pid.back() == '\n' || pid.back() == ' '))
                    pid.pop_back();
                  return "another run" +
                         (pid.empty() ? std::string() :
                                        " (process " + pid + ")") +
                         " is writing into '" + folder + "' (it holds '" +
                         file +
                         "'); wait for it to end or choose another Output "
                         "folder.";
                }
              return "cannot lock '" + file + "': " + std::strerror(error) +
                     ".";
            }
          struct stat by_descriptor, by_path;
          {
            char       content[64] = {0};
            const auto n    = ::pread(fd, content, sizeof(content) - 1, 0);
            bool       ours = true;
            for (ssize_t i = 0; i < n; ++i)
              ours =
                ours && (std::isdigit(static_cast<unsigned char>(content[i])) ||
                         content[i] == '\n');
            if (::fstat(fd, &by_descriptor) != 0 ||
                !S_ISREG(by_descriptor.st_mode) || n < 0 ||
                by_descriptor.st_size > 32 || !ours)
              {
                ::close(fd);
                return "'" + file +
                       "' exists and is not a lock file of this program; "
                       "remove it or choose another Output folder.";
              }
          }
          if (::fstat(fd, &by_descriptor) == 0 &&
              ::stat(file.c_str(), &by_path) == 0 &&
              by_descriptor.st_dev == by_path.st_dev &&
              by_descriptor.st_ino == by_path.st_ino)
            {
              const std::string pid = std::to_string(::getpid()) + "\n";
              if (::ftruncate(fd, 0) == 0)
                (void)!::pwrite(fd, pid.c_str(), pid.size(), 0);
              descriptor = fd;
              path       = file;
              return "";
            }
          ::close(fd);
        }
      return "cannot lock '" + file + "': it keeps being replaced.";
    }



    void
    FolderLock::release()
    {
      if (descriptor < 0)
        return;
      ::unlink(path.c_str());
      ::close(descriptor);
      descriptor = -1;
      path.clear();
    }
  } // namespace Output
} // namespace InvertibleElasticity
